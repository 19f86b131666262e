label_0 = "closed"; time_0 = 1.079568; q_0 = 0.132
annulus_z_0 = -0.011437; prolapse_0 = -0.03761
label_1 = "unloading"; time_1 = 1.289484; q_1 = 0.309
annulus_z_1 = -0.011163; prolapse_1 = -0.04410
label_2 = "opening"; time_2 = 1.359456; q_2 = 35.181
annulus_z_2 = -0.011470; prolapse_2 = -0.07841
label_3 = "just open"; time_3 = 1.389444; q_3 = 373.980
annulus_z_3 = -0.012478; prolapse_3 = -0.08575
label_4 = "peak flow"; time_4 = 1.419432; q_4 = 466.460
annulus_z_4 = -0.013380; prolapse_4 = -0.08523
label_5 = "decelerating"; time_5 = 1.489404; q_5 = 412.041
annulus_z_5 = -0.014333; prolapse_5 = -0.08640
label_6 = "closing"; time_6 = 1.569372; q_6 = -141.008
annulus_z_6 = -0.013795; prolapse_6 = -0.08375
label_7 = "just closed"; time_7 = 1.599360; q_7 = -22.920
annulus_z_7 = -0.012830; prolapse_7 = -0.04691
panels = 8; wmax = 294.434; half_width = 2.25; z_lo = -4; z_hi = 5
