# Every physical and numerical parameter of every table and figure, at the paper's values.
# A rule reruns when, and only when, the sections it reads change (see Snakefile).

# Section 2.1: Table 1 and Figure 3 (experimental data and the capstan equation (1)).
experiment:
  raw_data: data/table1_raw.csv   # raw repeats and the printed means of Table 1
  contact_angle_deg: 63.5         # theta = 127*pi/360 rad, the arm phantom's arc of contact
