label_0 = "closed"; time_0 = 1.881504; q_0 = 0.083
annulus_z_0 = -0.010470; prolapse_0 = -0.09123
label_1 = "unloading"; time_1 = 2.091672; q_1 = 0.350
annulus_z_1 = -0.010219; prolapse_1 = -0.09364
label_2 = "opening"; time_2 = 2.161728; q_2 = 52.132
annulus_z_2 = -0.010684; prolapse_2 = -0.09689
label_3 = "just open"; time_3 = 2.191752; q_3 = 352.360
annulus_z_3 = -0.011073; prolapse_3 = -0.09696
label_4 = "peak flow"; time_4 = 2.231784; q_4 = 429.034
annulus_z_4 = -0.011918; prolapse_4 = -0.09485
label_5 = "decelerating"; time_5 = 2.301840; q_5 = 396.667
annulus_z_5 = -0.011973; prolapse_5 = -0.09582
label_6 = "closing"; time_6 = 2.371896; q_6 = -11.315
annulus_z_6 = -0.011954; prolapse_6 = -0.09551
label_7 = "end of beat"; time_7 = 2.391912; q_7 = 60.433
annulus_z_7 = -0.010671; prolapse_7 = -0.08979
panels = 8; wmax = 474.108; half_width = 2.25; z_lo = -4; z_hi = 5
