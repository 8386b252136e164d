$fn=50;
minkowski()
{
  cube([10,10,1]);
  cylinder(r=2,h=1);
}