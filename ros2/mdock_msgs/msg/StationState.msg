# A team mother's station each step (rt/mother/station/state): her state, whom she
# serves, what each capsule holds, and her record of each child (index id - 1).
std_msgs/Header header   # stamp: her step
uint32 docking_id        # the mission she works on (StationMission's)
uint8 state              # idle 0, fetching 1, lowering 2, releasing 3, turning 4, queueing 5, serving 6, stowing 7, returning 8, done 9
string state_name        # e.g. "serving"
string cause             # of her latest transition
uint8 current_child_id   # served, fetched or released; 0 none
uint8 mother_state       # the serve's machine (as MotherStatus)
uint8 capsules           # capsules fitted (at most 8)
uint8[8] capsule_child   # the child in each capsule; 0 empty
uint8[8] job             # none 0, to_retrieve 1, stowed 2, to_deploy 3, deployed 4, failed 5
int8[8] capsule          # the capsule it is meant for or in; -1 none
uint8[8] failure         # of a failed job: none 0, not_found 1, lost 2, timeout 3, collision 4, misaligned 5, child_failed 6
uint8[8] serves          # grants so far
float64[8] wait_s        # asking to dock, not served
float64[8] finished_s    # stowed, deployed or failed at (mission time); -1 not yet
uint32 peers             # children's features writers matched
