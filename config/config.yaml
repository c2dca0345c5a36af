# Default wetsim study: the paper's Figs. 2 and 4 (Marchand et al., PRL 2012).
# Units: angles in rad, tensions in gamma, lengths in the cut-off a.
# A swept key is a list or {linspace|logspace: [start, stop, num]}.

# closure_k: 0.477464829   # prefactor of eq. 4; default 3/(2 pi) (Flamant at x = a)
time_limit: 1800            # s per case (a study may set its own): then status = time_limit

studies:
  fig2:
    description: liquid angle selected by a rigid solid wedge, eq. 3 and DFT (Fig. 2)
    models: [analytic, dft]
    theta_Y: [0.96]
    gamma_SV: [1.0]
    resolution: default
    substrate:
      kind: rigid
      theta_S: {linspace: [1.6, 3.141592653589793, 21]}
  fig4:
    description: contact angles from Young to Neumann against softness (Fig. 4)
    models: [analytic]
    theta_Y: [0.96]
    gamma_SV: [1.0]
    substrate:
      kind: elastic
      softness: {logspace: [-2, 3, 31]}
      h_over_a: [1000]
      transmission: [normal, vectorial]
  fig4_dft:
    description: the same transition from the coupled DFT-elasticity numerics (Figs. 2 and 4)
    models: [dft]
    theta_Y: [0.96]
    gamma_SV: [1.0]
    resolution: default
    substrate:
      kind: elastic
      softness: {logspace: [-2, 3, 16]}
      h_over_a: [1000]
      transmission: [normal, vectorial]
  fig4_half_space:
    description: the vectorial soft end on the half-space, angles at a and at the corner (docs/theory.md 4.4)
    models: [dft]
    theta_Y: [0.96]
    gamma_SV: [1.0]
    # the solid (10 interface extents on the half-space) reaches 10 elastic lengths
    # gamma_wet/E at softness 1e4: the split of the corner's tilts is set at that scale
    resolution: {preset: default, extent: 20000}
    substrate:
      kind: elastic
      softness: {logspace: [1, 4, 7]}
      h_over_a: [.inf]
      transmission: [vectorial]
  vectorial_soft_end:
    description: the vectorial soft end on the half-space at two scales, the nose at a and the corner beyond, towards Neumann (docs/theory.md 4.4)
    models: [dft]
    theta_Y: [0.96, 1.2, 2.0]
    gamma_SV: [1.0, 3.0]
    # the interface reaches 2 elastic lengths at softness 1e5 (the solid, 10 times
    # longer, 10 elastic lengths gamma_wet/E); at ridge heights of 1e4 a the residual's
    # round-off floor is about 1e-11 softness/1e3, so the tolerance is the floor at 1e5
    resolution: {preset: default, extent: 200000, tolerance: 1.0e-9}
    substrate:
      kind: elastic
      softness: [100, 1000, 10000, 100000]
      h_over_a: [.inf]
      transmission: [vectorial]
  fig1:
    description: interface profiles, rigid (a), soft (b) and very soft, gamma/(E h) > 1 (c)
    models: [dft]
    theta_Y: [0.96]
    gamma_SV: [1.0]
    resolution: default
    substrate:
      kind: elastic
      softness: [0.01, 3.0, 100.0]
      h_over_a: [30]
      transmission: [normal]

  saturation:
    description: the deformation saturates when gamma/E reaches the layer thickness (Fig. 1c)
    models: [dft]
    theta_Y: [0.96]
    gamma_SV: [1.0]
    resolution: default
    substrate:
      kind: elastic
      softness: {logspace: [0, 4, 9]}
      h_over_a: [10, 100, 1000]
      transmission: [normal]
  # The liquid lens (docs/theory.md 4.5): phase S a liquid, every interface free; the
  # triangle needs gamma_SV > (1 + cos theta_Y)/2 = 0.787 at theta_Y = 0.96.
  lens:
    description: a liquid lens, every interface free, against Neumann's law (docs/theory.md 4.5)
    models: [analytic, dft]
    theta_Y: [0.96]
    gamma_SV: [0.9, 1.0, 1.5, 3.0]
    resolution: default
    substrate:
      kind: liquid
  lens_soft_end:
    description: the coupled normal-transmission solver's soft end against the lens
    models: [dft]
    theta_Y: [0.96]
    gamma_SV: [0.9, 1.0, 1.5, 3.0]
    resolution: default
    substrate:
      kind: elastic
      softness: {logspace: [2, 5, 4]}
      h_over_a: [1000]
      transmission: [normal]
  # Finite drops (docs/theory.md 4.6): on a rigid flat solid, and on a soft layer.
  drops_rigid:
    description: finite 2-D drops on a rigid flat solid against Young's and Laplace's laws (docs/theory.md 4.6)
    models: [dft]
    theta_Y: [0.96]
    gamma_SV: [1.0]
    resolution: default
    drop:
      half_width: {logspace: [2, 5, 4]}
    substrate:
      kind: rigid
  double_transition:
    description: "drops on a soft layer: the angle at a leaves Young's law at gamma/(E a) ~ 1, the apparent angle at gamma/(E R) ~ 1 (docs/theory.md 4.6)"
    models: [dft]
    theta_Y: [0.96]
    gamma_SV: [1.0]
    resolution: default
    time_limit: 600
    drop:
      half_width: [100, 1000, 10000, 100000]
    substrate:
      kind: elastic
      softness: {logspace: [-2, 4, 7]}
      h_over_a: [10000]
      transmission: [normal]

  double_transition_continuum:
    description: "the same drops as the continuum's: the exact membrane of the faces' tensions under the two lines and the Laplace pressure, the apparent angle from the tips' balance (docs/theory.md (R7), (R8))"
    models: [continuum]
    membrane: exact
    theta_Y: [0.96]
    gamma_SV: [1.0]
    resolution: default
    drop:
      half_width: [100, 1000, 10000, 100000]
    substrate:
      kind: elastic
      softness: {logspace: [-2, 4, 7]}
      h_over_a: [10000]
      transmission: [normal]

  # Hard cases: the corners of the range (gamma_SL > 0 needs gamma_SV > cos theta_Y,
  # so the wetting corner starts at gamma_SV = 1).  Table stress.
  hard_cases_wetting:
    description: corners of the range, theta_Y = 0.1 (gamma_SL = gamma_SV - 0.995)
    models: [analytic, dft]
    theta_Y: [0.1]
    gamma_SV: [1.0, 5.0]
    resolution: fast
    time_limit: 240
    substrate:
      kind: elastic
      softness: [1.0e-4, 10000]
      h_over_a: [10, 10000, .inf]
      transmission: [normal, vectorial]
  hard_cases_nonwetting:
    description: corners of the range, theta_Y = pi - 0.1
    models: [analytic, dft]
    theta_Y: [3.0415926535897931]
    gamma_SV: [0.2, 5.0]
    resolution: fast
    time_limit: 240
    substrate:
      kind: elastic
      softness: [1.0e-4, 10000]
      h_over_a: [10, 10000, .inf]
      transmission: [normal, vectorial]

# What accuracy costs in time: each representative case at a ladder of each
# resolution knob (the others at the default preset) and at every preset.
# Figure and table accuracy_cost (drawn whenever this section is present).  The default
# run holds a rigid and an elastic case; config/accuracy.yaml adds the soft end, the
# wedge and vectorial transmission (snakemake --cores 2 --configfile config/accuracy.yaml).
convergence:
  cases:
    flat_tY0.96: {theta_Y: 0.96, gamma_SV: 1.0, substrate: {kind: rigid}}
    normal_s10: {theta_Y: 0.96, gamma_SV: 1.0, substrate: {kind: elastic, softness: 10, h_over_a: 1000, transmission: normal}}
  # Each ladder halves its step (spacing, ratio - 1, 1/extent, 1/dft_extent) or
  # divides the tolerance by 100 (the tip's floor by 10: it binds only where it lies
  # above a tenth of the tip, a/softness); the reference is extrapolated from its two
  # finest rungs.
  ladders:
    refinement: [0.5, 1, 2]
    spacing_at_line: [0.2, 0.1, 0.05, 0.025]
    growth_ratio: [1.12, 1.06, 1.03, 1.015]
    extent: [250, 500, 1000, 2000, 4000]
    solid_growth_ratio: [1.48, 1.24, 1.12, 1.06]
    dft_extent: [1.5, 3, 6, 12]
    solid_spacing_at_line: [1.0e-3, 1.0e-4, 1.0e-5, 1.0e-6]
    tolerance: [1.0e-5, 1.0e-7, 1.0e-9, 1.0e-11]

figures:
  fig1_profiles: {studies: [fig1]}
  fig1c_saturation: {studies: [saturation]}
  fig2_liquid_vs_solid_angle: {studies: [fig2, fig4_dft]}
  fig4_angles_vs_softness: {studies: [fig4, fig4_dft, fig4_half_space]}
  lens_profiles: {studies: [lens]}
  double_transition: {studies: [double_transition, double_transition_continuum]}
  vectorial_soft_end: {studies: [vectorial_soft_end]}
  ridge_across_scales: {studies: [fig4_dft]}

tables:
  hard_cases: {studies: [hard_cases_wetting, hard_cases_nonwetting]}
  limits: {studies: [fig4, fig4_dft]}
  fig2_dft_vs_eq3: {studies: [fig2]}
  fig4_dft_vs_analytic: {studies: [fig4_dft]}
  saturation: {studies: [saturation]}
  lens_vs_neumann: {studies: [lens, lens_soft_end]}
  drops: {studies: [drops_rigid]}
  double_transition: {studies: [double_transition, double_transition_continuum]}
  vectorial_soft_end: {studies: [vectorial_soft_end]}
  ridge_across_scales: {studies: [fig4_dft, fig4_half_space]}

# Named targets: snakemake --cores 2 NAME builds a target's studies and every figure and
# table that reads one of them; default: false keeps them out of the default run.
targets:
  paper:
    description: the paper's Figs. 1, 2 and 4 and their tables
    studies: [fig1, saturation, fig2, fig4, fig4_dft, fig4_half_space]
  drops:
    description: drops on a soft layer, the DFT's and the continuum's (the double transition)
    studies: [double_transition, double_transition_continuum]
    default: false
  soft_end:
    description: the vectorial soft end at two scales (24 cases of 17-47 s each on a 2-core host)
    studies: [vectorial_soft_end]
    default: false
