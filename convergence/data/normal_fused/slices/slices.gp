label_0 = "closed"; time_0 = 1.080864; q_0 = 0.079
annulus_z_0 = -0.009839; prolapse_0 = -0.09233
label_1 = "unloading"; time_1 = 1.291032; q_1 = 0.313
annulus_z_1 = -0.009731; prolapse_1 = -0.09469
label_2 = "opening"; time_2 = 1.361088; q_2 = 33.673
annulus_z_2 = -0.009578; prolapse_2 = -0.09980
label_3 = "just open"; time_3 = 1.401120; q_3 = 355.716
annulus_z_3 = -0.010382; prolapse_3 = -0.10080
label_4 = "peak flow"; time_4 = 1.441152; q_4 = 397.433
annulus_z_4 = -0.011010; prolapse_4 = -0.09883
label_5 = "decelerating"; time_5 = 1.511208; q_5 = 369.198
annulus_z_5 = -0.011220; prolapse_5 = -0.09740
label_6 = "closing"; time_6 = 1.571256; q_6 = -23.532
annulus_z_6 = -0.011365; prolapse_6 = -0.09627
label_7 = "end of beat"; time_7 = 1.591272; q_7 = -257.959
annulus_z_7 = -0.010326; prolapse_7 = -0.09532
panels = 8; wmax = 544.734; half_width = 2.25; z_lo = -4; z_hi = 5
