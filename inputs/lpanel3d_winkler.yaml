# Winkler's L-shaped concrete panel (inputs/lpanel2d_winkler.yaml) as the 3D body it
# is: a crack from the re-entrant corner through the panel's thickness, grown
# quasi-statically in the coupled model (docs/fracture.md, "The L-shaped panel in 3D").
#   500 x 500 x 100 mm less [250, 500] x [0, 250] through the thickness
#   (domain.cutouts, 3D); E = 25 850 MPa, G0 = 0.089 N/mm, nu = 1/4 (bond-based PD's
#   in 3D). dx = 10 mm (51 x 51 x 11 nodes, 6 875 of them removed), m = 3 (delta =
#   30 mm), moment-matched weights; 8-node hexahedra elsewhere.
#   The face y = 0 of the vertical arm (x in [0, 250]) fixed; the line x = 470,
#   y = 250 (through the thickness) on the lower face of the horizontal arm pushed up
#   by v = lambda 0.8 mm over 80 load steps. PD box x in [0, 280], y in [220, 400],
#   through the thickness (5 962 PD nodes).
#   mpirun -np 2 fempd run inputs/lpanel3d_winkler.yaml    (10 to 20 minutes, 341 MB per rank)
# Expected (measured by fempd on 2 ranks, docs/fracture.md, "The L-shaped panel in
# 3D"): a linear rise at 63.5 kN/mm (the hexahedra alone: 61.0; the 2D plane-stress
# panel: 62.7), the first bonds break at step 16 (0.16 mm, 10.2 kN), the peak 13.16 kN
# at step 22 (0.22 mm; the 2D bond-based panel 14.39 kN at 0.23 mm, the experiment
# 7.22 kN at 0.21 mm), then the load falls (0.80 kN at 0.55 mm) as the crack runs from
# the corner across the vertical arm, through all 11 node planes, to complete failure
# at step 57 (0.57 mm), 49 398 bonds broken, 2 352 N mm dissipated.
# tests/app/test_lpanel_3d.cpp runs it at dx = 25 (the load line at x = 475, a wider PD
# box): the cut-out, the elastic stiffness against the hexahedra alone, and the crack
# through every node plane across the arm, to complete failure.
parameters:
  model: coupled   # coupled | pd
variants:
  model:
    pd: {regions.pd: all}
    coupled: {}
domain:
  dimension: 3
  x: [0, 500]
  y: [0, 500]
  z: [0, 100]
  spacing: 10
  cutouts:
    - {x: [250, 500], y: [0, 250], z: [0, 100]}
material:
  E: 25850
  nu: 0.25
regions:
  pd:
    - {x: [0, 280], y: [220, 400], z: [0, 100]}
peridynamics:
  m: 3
fracture:
  fracture_energy: 0.089
  load_steps: 80
job:
  type: static
  constraints:
    - {box: {x: [0, 250], y: [0, 0], z: [0, 100]}, u: 0, v: 0, w: 0}
    - {box: {x: [470, 470], y: [250, 250], z: [0, 100]}, v: 0.8}
