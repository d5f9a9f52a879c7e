# One child's progress in a mission, as the mother sees it (an action's feedback).
uint8 child_id           # 1..8; 0 a child alone
string job               # none, to_retrieve, stowed, to_deploy, deployed, failed
string task_state        # its task state from its latest features (e.g. "approaching"); "" not heard
int8 queue_position      # 0 served now, 1.. waiting in that order; -1 not asking
int8 capsule             # the capsule it is meant for or in (0-based); -1 none
float64 elapsed_s        # since the mission began (mission time)
uint16 retries           # serves of it that had to be repeated
float64 features_age_s   # since its latest features arrived; -1 none yet
