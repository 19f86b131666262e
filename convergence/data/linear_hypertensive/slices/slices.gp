label_0 = "closed"; time_0 = 0.269892; q_0 = 1.069
annulus_z_0 = -0.014483; prolapse_0 = 0.19449
label_1 = "unloading"; time_1 = 0.459816; q_1 = 1.372
annulus_z_1 = -0.014397; prolapse_1 = 0.11882
label_2 = "opening"; time_2 = 0.529788; q_2 = 18.735
annulus_z_2 = -0.013903; prolapse_2 = 0.03811
label_3 = "just open"; time_3 = 0.569772; q_3 = 53.440
annulus_z_3 = -0.012336; prolapse_3 = -0.06213
label_4 = "peak flow"; time_4 = 0.619752; q_4 = 334.348
annulus_z_4 = -0.012647; prolapse_4 = -0.05927
label_5 = "decelerating"; time_5 = 0.689724; q_5 = 321.706
annulus_z_5 = -0.012666; prolapse_5 = -0.05949
label_6 = "closing"; time_6 = 0.759696; q_6 = 14.394
annulus_z_6 = -0.012645; prolapse_6 = -0.05664
label_7 = "just closed"; time_7 = 0.789684; q_7 = 14.845
annulus_z_7 = -0.013342; prolapse_7 = -0.00455
panels = 8; wmax = 421.486; half_width = 2.25; z_lo = -4; z_hi = 5
