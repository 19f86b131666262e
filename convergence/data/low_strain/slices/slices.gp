label_0 = "closed"; time_0 = 1.080864; q_0 = -0.078
annulus_z_0 = -0.009935; prolapse_0 = -0.09121
label_1 = "unloading"; time_1 = 1.291032; q_1 = 0.131
annulus_z_1 = -0.009876; prolapse_1 = -0.09367
label_2 = "opening"; time_2 = 1.361088; q_2 = 34.886
annulus_z_2 = -0.009779; prolapse_2 = -0.09959
label_3 = "just open"; time_3 = 1.391112; q_3 = 313.954
annulus_z_3 = -0.010085; prolapse_3 = -0.10087
label_4 = "peak flow"; time_4 = 1.421136; q_4 = 393.592
annulus_z_4 = -0.010678; prolapse_4 = -0.09972
label_5 = "decelerating"; time_5 = 1.491192; q_5 = 376.173
annulus_z_5 = -0.011247; prolapse_5 = -0.09685
label_6 = "closing"; time_6 = 1.571256; q_6 = -24.110
annulus_z_6 = -0.011450; prolapse_6 = -0.09651
label_7 = "just closed"; time_7 = 1.591272; q_7 = 11.595
annulus_z_7 = -0.010275; prolapse_7 = -0.09189
panels = 8; wmax = 467.13; half_width = 2.25; z_lo = -4; z_hi = 5
