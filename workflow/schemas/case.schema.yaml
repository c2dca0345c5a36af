$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  One wetsim case (wetsim solve CASE.yaml, or a case of the accuracy-cost study).
  Structure, types and single-value ranges are checked here; cross-field rules
  (gamma_SL = gamma_SV - cos theta_Y > 0, the dft's softness range, a drop on a
  flat solid, a liquid substrate's Neumann triangle) by wetsim.cases.case, which
  names the key and its allowed range. A number may be written as YAML writes it or
  as text ('inf', '1e3'); 'inf' (also '.inf', 'infinity') is infinity where a range
  allows it.
# A number and a resolution are defined in config.schema.yaml, so that the config (which
# Snakemake validates at every start) validates without reading another file.
type: object
additionalProperties: false
required: [theta_Y, gamma_SV, substrate]
properties:
  model:
    enum: [analytic, dft, continuum]
    default: analytic
    description: >-
      analytic: the wedge model, paper eqs. 3-8; dft: the sharp-kink DFT; continuum: the
      elastocapillary ridge under the liquid's line force (docs/theory.md 4.7)
  theta_Y:
    $ref: "config.schema.yaml#/$defs/number"
    description: Young's angle, rad, in (0, pi)
  gamma_SV:
    $ref: "config.schema.yaml#/$defs/number"
    description: solid-vapour tension / gamma, > 0, with gamma_SL = gamma_SV - cos theta_Y > 0
  substrate:
    type: object
    required: [kind]
    description: the solid (or liquid) the liquid sits on, and the effects it calls for
    properties:
      kind:
        enum: [rigid, elastic, liquid]
        description: "rigid: a wedge; elastic: the incompressible layer; liquid: the lens"
    allOf:
      - if: {properties: {kind: {const: liquid}}}
        then:
          additionalProperties: false
          properties:
            kind: {const: liquid}
      - if: {properties: {kind: {const: rigid}}}
        then:
          additionalProperties: false
          properties:
            kind: {const: rigid}
            theta_S:
              $ref: "config.schema.yaml#/$defs/number"
              default: 3.141592653589793
              description: opening angle of the rigid wedge, rad, in (0, pi] (the default, pi, is flat)
      - if: {properties: {kind: {const: elastic}}}
        then:
          additionalProperties: false
          required: [kind, softness]
          properties:
            kind: {const: elastic}
            softness:
              $ref: "config.schema.yaml#/$defs/number"
              description: "gamma/(E a), in [0, inf]; 0 = rigid (dft: at most 1e5)"
            h_over_a:
              $ref: "config.schema.yaml#/$defs/number"
              default: inf
              description: layer thickness / a, in (1, inf]; inf = the half-space
            transmission:
              enum: [normal, vectorial]
              default: normal
              description: how the capillary stress reaches the solid (docs/theory.md 4)
            horizontal_displacement:
              type: boolean
              description: "dft: move the surface by u_x too (default false: heights u_z(x), the paper's model; true with neo_hookean)"
            elasticity:
              enum: [linear, neo_hookean]
              default: linear
              description: "the solid's law: linear (the paper's) or the incompressible neo-Hookean layer at finite strain (dft, finite h_over_a; docs/theory.md 3.5)"
  drop:
    type: object
    additionalProperties: false
    required: [half_width]
    description: "a finite 2-D drop (dft or continuum, flat solid; docs/theory.md 4.6, (R8)); absent: the wedge"
    properties:
      half_width:
        $ref: "config.schema.yaml#/$defs/number"
        description: half-width / a, in [5, 1e6]
  line_force:
    type: object
    additionalProperties: false
    description: "continuum only: the liquid's pull on the line (docs/theory.md (R2), (R5))"
    properties:
      liquid_angle:
        oneOf:
          - {enum: [young, neumann, wedge, tip]}
          - $ref: "config.schema.yaml#/$defs/number"
        default: young
        description: >-
          the pull's angle to the undeformed surface: young (theta_Y), neumann (the corner's
          soft limit), wedge (eqs. 3-8), tip (eq. 3 at the ridge's own tip, (R7); a drop's,
          the default there), or a value in rad, in (0, pi)
      spread:
        $ref: "config.schema.yaml#/$defs/number"
        default: 0.0
        description: half-width (units of a) of the Lorentzian the force is spread over, in [0, 1e6]; 0 = concentrated
  membrane:
    enum: [linear, exact]
    default: linear
    description: >-
      continuum only: the surface's tension linear in its slopes (R1, the theory experiments
      fit) or with the exact inclination of the surface (R1a, the coupled solver's continuum
      stress)
  measure_distance:
    $ref: "config.schema.yaml#/$defs/number"
    default: 1.0
    description: arclength (units of a) of the chords that define the angles, > 0
  closure_k:
    $ref: "config.schema.yaml#/$defs/number"
    default: 0.477464829275686
    description: prefactor k of the analytic closure eq. 4, > 0 (default 3/(2 pi))
  resolution:
    $ref: "config.schema.yaml#/$defs/resolution"
    default: default
