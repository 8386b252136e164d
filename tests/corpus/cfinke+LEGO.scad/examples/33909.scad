use <../LEGO.scad>;

block(
    width=2,
    length=2,
    height=1/3,
    stud_matrix_string="**",
    stud_matrix_columns=2
);