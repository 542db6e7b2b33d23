# The driver's status registers (robotiq_2f_gripper_control).
uint8 gACT  # activation echo
uint8 gGTO  # go-to echo
uint8 gSTA  # 0 reset, 1 activating, 3 activation complete
uint8 gOBJ  # 0 moving, 1 object met while opening, 2 while closing, 3 at the requested position
uint8 gFLT  # fault code, 0 none
uint8 gPR   # requested position echo
uint8 gPO   # actual position: 0 open, 255 closed
uint8 gCU   # current (x 10 mA)
