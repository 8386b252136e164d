use <../LEGO.scad>;

block(
    width=1,
    length=2,
    height=5,
    stud_type="hollow"
);