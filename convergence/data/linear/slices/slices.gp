label_0 = "closed"; time_0 = 1.070856; q_0 = -4.712
annulus_z_0 = -0.012136; prolapse_0 = -0.05391
label_1 = "unloading"; time_1 = 1.271016; q_1 = -3.237
annulus_z_1 = -0.011939; prolapse_1 = -0.06069
label_2 = "opening"; time_2 = 1.341072; q_2 = 13.785
annulus_z_2 = -0.011876; prolapse_2 = -0.07152
label_3 = "just open"; time_3 = 1.401120; q_3 = 241.986
annulus_z_3 = -0.012242; prolapse_3 = -0.08209
label_4 = "peak flow"; time_4 = 1.461168; q_4 = 259.039
annulus_z_4 = -0.012623; prolapse_4 = -0.08061
label_5 = "decelerating"; time_5 = 1.511208; q_5 = 257.803
annulus_z_5 = -0.012754; prolapse_5 = -0.07841
label_6 = "closing"; time_6 = 1.571256; q_6 = 6.923
annulus_z_6 = -0.012926; prolapse_6 = -0.07486
label_7 = "end of beat"; time_7 = 1.591272; q_7 = -182.725
annulus_z_7 = -0.012638; prolapse_7 = -0.07078
panels = 8; wmax = 295.829; half_width = 2.25; z_lo = -4; z_hi = 5
