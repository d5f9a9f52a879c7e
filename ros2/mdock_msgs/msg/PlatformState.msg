# The lifting platform's sensors, read by both robots.
std_msgs/Header header
float64 position         # 0 lowered .. 1 raised
bool raised
bool lowered
bool child_on_platform   # the child rests wholly on it (and stands still)
bool undock_request      # the operator asks to undock (held while docked)
uint32 docking_id        # the docking under way (the robots start afresh on a new one); 0 none
bool child_held          # a team child's own reading: its capsule (or the platform) holds it
uint8[8] capsule_child    # the mother's capsule sensors: the child id each capsule holds, 0 empty
