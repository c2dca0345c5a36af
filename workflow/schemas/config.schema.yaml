$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  wetsim study configuration. Structure, types and single-value ranges are
  checked here; cross-field rules (gamma_SL = gamma_SV - cos theta_Y > 0) and
  generated grids are checked by wetsim.study when the cases are expanded.
type: object
additionalProperties: false
required: [studies, figures, tables]
$defs:
  number_or_grid:
    description: "a number, a list of numbers, or {linspace|logspace: [start, stop, num]}"
    oneOf:
      - type: number
      - type: array
        minItems: 1
        items: {type: number}
      - type: object
        additionalProperties: false
        minProperties: 1
        maxProperties: 1
        properties:
          linspace: {$ref: "#/$defs/triple"}
          logspace: {$ref: "#/$defs/triple"}
  triple:
    type: array
    prefixItems: [{type: number}, {type: number}, {type: integer, minimum: 1}]
    minItems: 3
    maxItems: 3
  study_list:
    type: array
    minItems: 1
    items: {type: string}
  study:
    type: object
    additionalProperties: false
    required: [theta_Y, gamma_SV, substrate]
    properties:
      description: {type: string}
      models:
        type: array
        minItems: 1
        items: {enum: [analytic, dft]}
        default: [analytic]
      theta_Y: {$ref: "#/$defs/number_or_grid", description: "Young's angle, rad, in (0, pi)"}
      gamma_SV: {$ref: "#/$defs/number_or_grid", description: "solid-vapour tension / gamma, > 0"}
      resolution:
        description: "dft: a preset (coarse, default, fine) or {preset, spacing_at_line, growth_ratio, core, extent, tolerance, max_iterations}"
        oneOf:
          - {enum: [coarse, default, fine]}
          - type: object
            additionalProperties: false
            properties:
              preset: {enum: [coarse, default, fine]}
              spacing_at_line: {type: number}
              growth_ratio: {type: number}
              core: {type: number}
              extent: {type: number}
              tolerance: {type: number}
              max_iterations: {type: integer}
      measure_distance:
        type: number
        exclusiveMinimum: 0
        default: 1.0
        description: arclength (units of a) of the chords that define the angles
      substrate:
        type: object
        required: [kind]
        oneOf:
          - additionalProperties: false
            properties:
              kind: {const: rigid}
              theta_S: {$ref: "#/$defs/number_or_grid", description: "rigid wedge angle, rad, in (0, pi]"}
          - additionalProperties: false
            required: [kind, softness]
            properties:
              kind: {const: elastic}
              softness: {$ref: "#/$defs/number_or_grid", description: "gamma/(E a), in [0, inf]"}
              h_over_a: {$ref: "#/$defs/number_or_grid", description: "layer thickness / a, in (1, inf]"}
              transmission:
                type: array
                minItems: 1
                items: {enum: [normal, vectorial]}
              horizontal_displacement:
                type: boolean
                description: "dft: move the surface by u_x too (default false: heights u_z(x), the paper's model)"
properties:
  closure_k:
    type: number
    exclusiveMinimum: 0
    description: prefactor k of the analytic closure eq. 4 (default 3/(2 pi), Flamant at x = a)
  studies:
    type: object
    minProperties: 1
    additionalProperties: {$ref: "#/$defs/study"}
    propertyNames: {pattern: "^[A-Za-z0-9_-]+$"}
  figures:
    type: object
    additionalProperties: false
    properties:
      fig2_liquid_vs_solid_angle:
        type: object
        additionalProperties: false
        required: [studies]
        properties: {studies: {$ref: "#/$defs/study_list"}}
      fig4_angles_vs_softness:
        type: object
        additionalProperties: false
        required: [studies]
        properties: {studies: {$ref: "#/$defs/study_list"}}
      fig1c_saturation:
        type: object
        additionalProperties: false
        required: [studies]
        properties: {studies: {$ref: "#/$defs/study_list"}}
      fig1_profiles:
        type: object
        additionalProperties: false
        required: [studies]
        properties: {studies: {$ref: "#/$defs/study_list"}}
  tables:
    type: object
    additionalProperties: false
    properties:
      limits:
        type: object
        additionalProperties: false
        required: [studies]
        properties: {studies: {$ref: "#/$defs/study_list"}}
      fig2_dft_vs_eq3:
        type: object
        additionalProperties: false
        required: [studies]
        properties: {studies: {$ref: "#/$defs/study_list"}}
      fig4_dft_vs_analytic:
        type: object
        additionalProperties: false
        required: [studies]
        properties: {studies: {$ref: "#/$defs/study_list"}}
      saturation:
        type: object
        additionalProperties: false
        required: [studies]
        properties: {studies: {$ref: "#/$defs/study_list"}}
