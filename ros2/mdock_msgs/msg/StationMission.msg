# The mission a team's mother is given (rt/mother/mission); bit i - 1 of a mask is child id i.
std_msgs/Header header
uint32 docking_id        # the mission under way; a new id starts afresh
uint32 retrieve_mask     # children to dock and stow
uint32 deploy_mask       # children to put down
uint8 policy             # grants: 0 fifo, 1 nearest (largest su), 2 priority
int8[8] stowed_capsule   # child i + 1 is in this capsule (0-based) at the start; -1 none
