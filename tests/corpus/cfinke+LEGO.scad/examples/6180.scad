use <../LEGO.scad>;

block(
    width=4,
    length=6,
    height=1/3,
    stud_matrix_string="******
*____*
*____*
*____*",
    stud_matrix_columns=6
);