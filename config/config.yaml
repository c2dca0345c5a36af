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
      softness: {logspace: [-2, 3, 41]}
      h_over_a: [1000]
      transmission: [normal, vectorial]

figures:
  fig2_liquid_vs_solid_angle: {study: fig2}
  fig4_angles_vs_softness: {study: fig4}

tables:
  limits: {study: fig4}
  fig2_dft_vs_eq3: {study: fig2}
