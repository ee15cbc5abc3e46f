# The L-shaped concrete panel of Winkler et al. (2001): a crack from the re-entrant
# corner, grown quasi-statically in the coupled model (docs/fracture.md, "The L-shaped
# panel").
#   500 x 500 mm square less its lower-right quarter [250, 500] x [0, 250]
#   (domain.cutouts), thickness 100 mm, plane stress; E = 25 850 MPa and
#   G0 = 0.089 N/mm (the values phase-field studies of the test use); nu = 1/3 with
#   bond-based PD (its fixed value), 0.18 (the concrete's) with pd_model = lps.
#   Bottom edge of the vertical arm, y = 0 for x in [0, 250], fixed; the node
#   (470, 250) on the lower face of the horizontal arm, 30 mm from its end, pushed
#   up by v = lambda 0.8 mm over 80 load steps. PD box x in [0, 280], y in [220, 400]
#   around the corner and the path the experiments' cracks took; the rest finite
#   elements. dx = 10 mm, m = 3 (delta = 30 mm), moment-matched weights.
#   fempd run inputs/lpanel2d_winkler.yaml
#   fempd run inputs/lpanel2d_winkler.yaml --set parameters.pd_model=lps
#   finer: --set domain.spacing=5 (or 2.5; the box and the load point stay on grid lines)
# The experiment (Winkler's series A, as digitised in the lShapedPanelBenchmark
# repository, docs/fracture.md): peak 7.22 kN at 0.21 mm, then softening to 1.0 kN at
# 1 mm. Concrete softens; brittle PMB bonds do not, and their strength follows the
# horizon (s0 from G0 and delta), so fempd's peak lies above the experiment's.
# Expected (measured by fempd, docs/fracture.md): a linear rise at 62.7 kN/mm (the
# finite elements alone: 60.8), the peak 14.39 kN at 0.23 mm (LPS: 14.55 kN at 0.21 mm), then the
# load falls as the crack runs from the re-entrant corner across the vertical arm,
# rising as it goes, to complete failure near 0.64 mm (40 mm of the arm still whole).
# model = grow: PD only in a 60 x 60 mm box at the corner, growing where the finite
# elements strain past 0.5 s0 (fracture.grow_pd, docs/fracture.md, "A PD region that
# grows"): no guess of the path. Measured: peak 14.41 kN (0.15 % above the box's),
# complete failure one step later, 40 PD nodes growing to 420 (the box has 542).
#   fempd run inputs/lpanel2d_winkler.yaml --set parameters.model=grow
# With softening bonds elements turn PD at 0.5 s_peak, so the region reaches the
# support and the load point unless kept off them (fracture.grow_pd.exclude; PD next
# to a grip fails there or stiffens the body): peak 9.63 kN (0.29 % above the box's),
# 40 PD nodes growing to 775, with
#   fempd run inputs/lpanel2d_winkler.yaml --set parameters.model=grow --set parameters.bonds=softening \
#     --set 'fracture.grow_pd={strain: 0.5, margin: 2, exclude: [{x: [0, 250], y: [0, 60]}, {x: [380, 500], y: [250, 500]}]}'
# (without `exclude`: 8.67 kN, the arm failing at its clamped edge).
# tests/app/test_lpanel.cpp checks the path, the cut-out and the elastic stiffness,
# and the grown region's peak and path against the box's.
parameters:
  model: coupled   # coupled | pd | grow
  pd_model: bond   # bond (nu = 1/3) | lps (nu = 0.18)
  bonds: brittle   # brittle | softening | bilinear (bond-based: the concrete's tensile strength 2.7 MPa; linear or Petersson's bilinear branch)
variants:
  model:
    pd: {regions.pd: all}
    coupled: {}
    grow: {regions.pd: [{x: [220, 280], y: [220, 280]}], fracture.grow_pd: {strain: 0.5, margin: 2}}
  pd_model:
    bond: {}
    lps: {peridynamics.model: lps, material.nu: 0.18}
  bonds:
    brittle: {}
    softening: {fracture.softening: {strength: 2.7}}
    bilinear: {fracture.softening: {strength: 2.7, shape: bilinear}}
domain:
  dimension: 2
  x: [0, 500]
  y: [0, 500]
  spacing: 10
  cutouts:
    - {x: [250, 500], y: [0, 250]}
material:
  E: 25850
  nu: 0.3333333333333333
  thickness: 100
  plane: stress
regions:
  pd:
    - {x: [0, 280], y: [220, 400]}
peridynamics:
  m: 3
fracture:
  fracture_energy: 0.089
  load_steps: 80
job:
  type: static
  constraints:
    - {segment: [[0, 0], [250, 0]], u: 0, v: 0}
    - {point: [470, 250], v: 0.8}
