# What the mother of a team tells every child each step (rt/mother/status): the grant and
# the waits.
std_msgs/Header header   # stamp: her step
uint32 seq
uint8 mother_state       # the serve's machine: linking 0, aligning 1, directing 2, lifting 3, holding 4, lowering 5, idle 6, failed 7
uint8 station_state      # idle 0, fetching 1, lowering 2, releasing 3, turning 4, queueing 5, serving 6, stowing 7, returning 8, done 9
uint8 served_child_id    # granted: it may come in; 0 none (the others wait)
uint8 release_child_id   # lowered on the platform: it may back out; 0 none
bool release_park_given  # ... and park at release_park
geometry_msgs/Pose2D release_park  # in her frame (base_link): x, y in m, theta in rad
bool sweep_blocked       # a robot inside her sweep holds her turn
bool halted              # her mission was canceled: every child holds still until the next
