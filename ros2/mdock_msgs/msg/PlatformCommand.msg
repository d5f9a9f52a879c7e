# The mother's command to her lifting platform.
std_msgs/Header header
uint8 command            # 0 hold, 1 raise, 2 lower
