# Contact explosion: 50 g of TNT (a sphere, radius 19.5 mm) touching the centre of a clamped
# 0.4 m x 0.4 m mild-steel plate, 3 mm thick, in water, nothing behind the plate (void-backed).
# Quarter model: the water box's x = 0 and y = 0 sides are symmetry planes through the charge's
# axis (the plate gets the symmetry conditions there), its other sides open with an absorbing
# layer. The coarse level (6 mm particles, about 3 per charge radius); run.py runs 6, 4 and 3 mm.
scene: plate_charge
end_time: 4e-4
output_interval: 2e-5
charge:
  mass: 0.05
  standoff: 0
water:
  box: 0,0.2,0,0.2,-0.15,0
  boundary: wall,open,wall,open,open,open
  pressure: 0
sph:
  dx: 0.006
  density: continuity
  sponge_width: 0.03
shell:
  plate_cells: 40,40
  part_plate_thickness: 0.003
  part_plate_material: steel
cpl:
  structure: fem
