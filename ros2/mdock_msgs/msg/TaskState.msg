# A robot's task state, published each step.
std_msgs/Header header   # stamp: when the step ran
uint8 robot              # 0 child, 1 mother
uint8 mode               # 0 coordinated, 1 independent
uint8 state              # the robot's state (see state_name)
string state_name        # e.g. "matching"
uint8 failure            # none 0, not_found 1, lost 2, timeout 3, collision 4, misaligned 5, child_failed 6
string cause             # of the latest transition, e.g. "C3: entry condition (eq. 7) holds"
uint32 steps             # task steps run
uint32 frames            # child: frames processed; mother: features messages taken
uint32 frames_found      # child: with the benchmark found; mother: messages accepted
uint32 rejected          # mother: duplicate or late messages not acted on
uint32 c4_events         # child
uint32 retries           # child
uint32 docking_id        # the docking this robot works on (PlatformState's)
uint32 peers             # the features link's other end: child, readers matched; mother, writers matched
