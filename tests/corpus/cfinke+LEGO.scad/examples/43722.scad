use <../LEGO.scad>;

block(
    width=2,
    length=3,
    height=1/3,
    type="wing",
    wing_type="right",
    wing_base_length=0,
    wing_end_width=1,
    stud_notches=true
);