label_0 = "closed"; time_0 = 1.080864; q_0 = 0.079
annulus_z_0 = -0.009320; prolapse_0 = -0.08400
label_1 = "unloading"; time_1 = 1.291032; q_1 = 0.311
annulus_z_1 = -0.009174; prolapse_1 = -0.08520
label_2 = "opening"; time_2 = 1.361088; q_2 = 33.302
annulus_z_2 = -0.008761; prolapse_2 = -0.08740
label_3 = "just open"; time_3 = 1.391112; q_3 = 315.006
annulus_z_3 = -0.009294; prolapse_3 = -0.08863
label_4 = "peak flow"; time_4 = 1.431144; q_4 = 392.080
annulus_z_4 = -0.010487; prolapse_4 = -0.08770
label_5 = "decelerating"; time_5 = 1.501200; q_5 = 367.324
annulus_z_5 = -0.010729; prolapse_5 = -0.08654
label_6 = "closing"; time_6 = 1.571256; q_6 = -23.110
annulus_z_6 = -0.010668; prolapse_6 = -0.08602
label_7 = "end of beat"; time_7 = 1.591272; q_7 = 72.961
annulus_z_7 = -0.010306; prolapse_7 = -0.08496
panels = 8; wmax = 277.379; half_width = 2.25; z_lo = -4; z_hi = 5
