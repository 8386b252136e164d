use <../LEGO.scad>;

block(
    width=1,
    length=4,
    height=1/3,
    stud_matrix_string="*__*",
    stud_matrix_columns=4
);