# The whole accuracy-cost study (the shipped table src/wetsim/data/accuracy_cost.csv):
#   snakemake --cores 2 --configfile config/accuracy.yaml
# Snakemake merges this file into config/config.yaml: its cases join the default run's
# two (flat_tY0.96, normal_s10) on the same ladders, and the figure and tables
# accuracy_cost are drawn from all ten.  About an hour on 2 cores from scratch.
convergence:
  cases:
    flat_tY0.3: {theta_Y: 0.3, gamma_SV: 1.0, substrate: {kind: rigid}}
    flat_tY0.96: {theta_Y: 0.96, gamma_SV: 1.0, substrate: {kind: rigid}}
    flat_tY2.6: {theta_Y: 2.6, gamma_SV: 1.0, substrate: {kind: rigid}}
    wedge_tS2.5: {theta_Y: 0.96, gamma_SV: 1.0, substrate: {kind: rigid, theta_S: 2.5}}
    normal_s10: {theta_Y: 0.96, gamma_SV: 1.0, substrate: {kind: elastic, softness: 10, h_over_a: 1000, transmission: normal}}
    normal_s1000: {theta_Y: 0.96, gamma_SV: 1.0, substrate: {kind: elastic, softness: 1000, h_over_a: 1000, transmission: normal}}
    vectorial_s10: {theta_Y: 0.96, gamma_SV: 1.0, substrate: {kind: elastic, softness: 10, h_over_a: 1000, transmission: vectorial}}
    vectorial_s1000: {theta_Y: 0.96, gamma_SV: 1.0, substrate: {kind: elastic, softness: 1000, h_over_a: 1000, transmission: vectorial}}
    normal_s1e4: {theta_Y: 0.96, gamma_SV: 1.0, substrate: {kind: elastic, softness: 10000, h_over_a: 1000, transmission: normal}}
    vectorial_s1e4: {theta_Y: 0.96, gamma_SV: 1.0, substrate: {kind: elastic, softness: 10000, h_over_a: 1000, transmission: vectorial}}
