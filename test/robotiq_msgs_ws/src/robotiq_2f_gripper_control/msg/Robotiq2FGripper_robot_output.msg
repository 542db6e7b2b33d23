# The driver's command registers (robotiq_2f_gripper_control).
uint8 rACT  # 1: activate
uint8 rGTO  # 1: go to the requested position
uint8 rATR  # 1: automatic release
uint8 rPR   # requested position: 0 open, 255 closed
uint8 rSP   # speed
uint8 rFR   # force
