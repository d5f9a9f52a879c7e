# What became of one child of a mission (an action's result).
uint8 child_id           # 1..8; 0 a child alone
bool success
uint16 error_code        # mdock_msgs/action codes: 0 none, 901..914, 999 (README, "Actions")
string error_msg         # one line; "" on success
string job               # where it ended: stowed, deployed, failed, to_retrieve, to_deploy, none
int8 capsule             # the capsule that holds it (0-based); -1 none
float64 time_s           # stowed, deployed or failed at (mission time); -1 never
uint16 retries           # serves of it that had to be repeated
float64 final_dxe_m      # her estimate of its lateral offset from the entry axis at its last grant (eqs. 1-6 inverted); NaN unknown
float64 final_dalpha_rad # and of its heading off that axis; NaN unknown
