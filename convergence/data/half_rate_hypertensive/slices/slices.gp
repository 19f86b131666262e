label_0 = "closed"; time_0 = 0.279888; q_0 = 0.105
annulus_z_0 = -0.010865; prolapse_0 = -0.02725
label_1 = "unloading"; time_1 = 0.489804; q_1 = 0.295
annulus_z_1 = -0.010414; prolapse_1 = -0.03333
label_2 = "opening"; time_2 = 0.559776; q_2 = 20.206
annulus_z_2 = -0.009636; prolapse_2 = -0.06959
label_3 = "just open"; time_3 = 0.589764; q_3 = 216.991
annulus_z_3 = -0.010943; prolapse_3 = -0.08425
label_4 = "peak flow"; time_4 = 0.619752; q_4 = 351.467
annulus_z_4 = -0.011781; prolapse_4 = -0.08643
label_5 = "decelerating"; time_5 = 0.689724; q_5 = 332.468
annulus_z_5 = -0.012336; prolapse_5 = -0.08558
label_6 = "closing"; time_6 = 0.759696; q_6 = 8.072
annulus_z_6 = -0.012394; prolapse_6 = -0.08415
label_7 = "just closed"; time_7 = 0.799680; q_7 = -8.499
annulus_z_7 = -0.011761; prolapse_7 = -0.04062
panels = 8; wmax = 266.283; half_width = 2.25; z_lo = -4; z_hi = 5
