# Default wetsim study: the paper's Figs. 2 and 4 (Marchand et al., PRL 2012).
# Units: angles in rad, tensions in gamma, lengths in the cut-off a.
# A swept key is a list or {linspace|logspace: [start, stop, num]}.

# closure_k: 0.477464829   # prefactor of eq. 4; default 3/(2 pi) (Flamant at x = a)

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

figures:
  fig1_profiles: {studies: [fig1]}
  fig1c_saturation: {studies: [saturation]}
  fig2_liquid_vs_solid_angle: {studies: [fig2, fig4_dft]}
  fig4_angles_vs_softness: {studies: [fig4, fig4_dft]}

tables:
  limits: {studies: [fig4, fig4_dft]}
  fig2_dft_vs_eq3: {studies: [fig2]}
  fig4_dft_vs_analytic: {studies: [fig4_dft]}
  saturation: {studies: [saturation]}
