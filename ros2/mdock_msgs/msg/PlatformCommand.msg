# The mother's command to her lifting platform.
std_msgs/Header header
uint8 command            # 0 hold, 1 raise, 2 lower
int8 capsule             # raise to this capsule's level (0-based); -1 the top
