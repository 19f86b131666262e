label_0 = "frame 33"; time_0 = 0.809676; q_0 = -4.536
label_1 = "frame 41"; time_1 = 0.889644; q_1 = -0.173
label_2 = "frame 50"; time_2 = 0.979608; q_2 = 0.050
label_3 = "frame 59"; time_3 = 1.069572; q_3 = 0.072
label_4 = "frame 67"; time_4 = 1.149540; q_4 = 0.084
label_5 = "frame 76"; time_5 = 1.239504; q_5 = 0.181
label_6 = "frame 85"; time_6 = 1.329468; q_6 = 4.092
label_7 = "frame 94"; time_7 = 1.419432; q_7 = 460.845
panels = 8; wmax = 312.64; half_width = 2.25; z_lo = -4; z_hi = 5
