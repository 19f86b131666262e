label_0 = "closed"; time_0 = 1.069572; q_0 = 0.670
annulus_z_0 = -0.014274; prolapse_0 = 0.08891
label_1 = "unloading"; time_1 = 1.269492; q_1 = 1.058
annulus_z_1 = -0.014044; prolapse_1 = 0.04328
label_2 = "opening"; time_2 = 1.339464; q_2 = 25.802
annulus_z_2 = -0.012817; prolapse_2 = -0.01901
label_3 = "just open"; time_3 = 1.379448; q_3 = 225.546
annulus_z_3 = -0.013015; prolapse_3 = -0.05974
label_4 = "peak flow"; time_4 = 1.419432; q_4 = 448.333
annulus_z_4 = -0.013784; prolapse_4 = -0.06088
label_5 = "decelerating"; time_5 = 1.489404; q_5 = 402.350
annulus_z_5 = -0.014757; prolapse_5 = -0.06293
label_6 = "closing"; time_6 = 1.569372; q_6 = -121.962
annulus_z_6 = -0.015029; prolapse_6 = -0.05973
label_7 = "end of beat"; time_7 = 1.599360; q_7 = -80.033
annulus_z_7 = -0.016545; prolapse_7 = 0.01798
panels = 8; wmax = 515.549; half_width = 2.25; z_lo = -4; z_hi = 5
