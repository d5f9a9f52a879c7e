# The image features the child sends the mother each frame (section 2 of the paper).
std_msgs/Header header   # stamp: when the frame was captured
uint32 seq               # one per frame; duplicates and late ones are dropped
bool found
float64 uh_px
float64 vh_px
float64 kh               # roll-corrected
float64 su_px
uint8 child_state        # linking 0, approaching 1, matching 2, directed 3, backing_off 4, repositioning 5, clearing 6, waiting 7, parking 8, docked 9, undocking 10, undocked 11, failed 12
uint8 child_id           # in a team, who speaks (1..8); 0 a child alone
int32 priority           # its dock request's priority (policy priority: higher first)
uint8 failure            # of a failed child: none 0, not_found 1, lost 2, timeout 3, collision 4, misaligned 5, child_failed 6
