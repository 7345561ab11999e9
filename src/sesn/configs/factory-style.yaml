# factory-detour.yaml plus two reward departures aimed at the driving style (issue 9): people's
# comfort distance d_s grows from 1.0 to 1.5 m (robot centre to body; walls keep d_w 0.6 m), so
# a safety-heavy w has a reason to keep more than ~0.7 m from a person, and r_m gets a
# continuous part (smooth_cost: -k(|dv|/v_c + |dphi|/phi_c + |phi|/PHI_MAX) per step), so a
# smoothness-heavy w has a reason to drive steadier below eqs. 18-19's thresholds. In the
# detour runs neither clearance to people nor jerk and AC moved with w (docs/preference/
# detour-runs). The evaluation's metrics keep the paper's d_s = 1 m.
extends: factory-detour
env:
  reward_params:
    d_s: 1.5                       # departure: people's comfort distance 1.5 m (paper: 1.0 m)
    smooth_cost: 0.5               # departure: continuous r_m term (0 in the paper)
