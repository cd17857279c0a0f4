# Contact explosion under the keel of a simplified midship section (a scaled model): 50 g of TNT
# (a sphere, radius 19.5 mm) touching the flat bottom, 4 mm thick, at midship on the centreline,
# under the centre girder and half-way between two floors. The section (ship_section.msh from
# ship_section.geo): flat bottom, bilge, side, deck and a double bottom (inner bottom, centre,
# side and margin girders, floors), 3 mm plates, mild steel; a quarter model (symmetry planes
# x = 0 at midship and y = 0 on the centreline), clamped on the bulkhead at x = 0.3 m. The water
# fills a box under the flat bottom only (the bottom is the wetted part); its open sides absorb.
scene: plate_charge
end_time: 3e-4
output_interval: 2e-5
charge:
  mass: 0.05
  standoff: 0
water:
  box: 0,0.3,0,0.3,-0.15,0
  boundary: wall,open,wall,open,open,open
  pressure: 0
sph:
  dx: 0.006
  density: continuity
  sponge_width: 0.03
shell:
  mesh: cases/ship_section/ship_section.msh
  part_bottom_thickness: 0.004
  part_bottom_material: steel
  part_inner_bottom_thickness: 0.003
  part_inner_bottom_material: steel
  # the centre girder (4 mm) lies on the symmetry plane y = 0: half of it
  part_centre_girder_half_thickness: 0.002
  part_centre_girder_half_material: steel
  part_girder_thickness: 0.003
  part_girder_material: steel
  part_floor_thickness: 0.003
  part_floor_material: steel
  part_bilge_thickness: 0.003
  part_bilge_material: steel
  part_side_thickness: 0.003
  part_side_material: steel
  part_deck_thickness: 0.003
  part_deck_material: steel
  # symmetry on x = 0 and y = 0, clamped on the bulkhead
  bc_xmin: ux,ry,rz
  bc_ymin: uy,rx,rz
  bc_xmax: clamped
cpl:
  structure: fem
  wetted_parts: bottom
