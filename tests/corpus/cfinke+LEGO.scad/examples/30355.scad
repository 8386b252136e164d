use <../LEGO.scad>;

block(
    width=6,
    length=12,
    height=1/3,
    type="wing",
    wing_type="left",
    wing_base_length=4,
    wing_end_width=3,
    stud_notches=true
);