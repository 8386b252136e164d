use <../LEGO.scad>;

block(
    width=1,
    length=4,
    height=1/3,
    type="tile"
);