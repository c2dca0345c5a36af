$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  wetsim scene (config/scenes/*.yaml): a liquid on a solid in physical units
  (pint strings such as '64 mN/m', '3 kPa', '50 um', '75 deg') or in the
  paper's plain numbers, and what the scene wants. Structure and types are
  checked here; units, dimensions and physics (E > 0, h > a, gamma_SL > 0,
  the ranges of the dimensionless numbers) by wetsim.studies.scenes.load_scene, with
  the key path in the message.
type: object
additionalProperties: false
required: [liquid, solid]
$defs:
  quantity:
    description: "a number followed by a unit pint knows ('3 kPa'), or 'inf' where allowed"
    type: string
    pattern: "^\\s*[-+]?(\\d|\\.\\d|inf)"
  number:
    description: "a plain number (dimensionless; .inf or 'inf' where allowed)"
    oneOf:
      - type: number
      - {type: string, pattern: "^\\s*\\+?\\.?inf\\s*$"}
  value:
    anyOf:
      - {$ref: "#/$defs/quantity"}
      - {$ref: "#/$defs/number"}
  triple:
    type: array
    prefixItems: [{type: number}, {type: number}, {type: integer, minimum: 1}]
    minItems: 3
    maxItems: 3
  grid:
    description: "{linspace|logspace: [start, stop, num], unit: U} (unit omitted: plain numbers)"
    type: object
    additionalProperties: false
    minProperties: 1
    properties:
      linspace: {$ref: "#/$defs/triple"}
      logspace: {$ref: "#/$defs/triple"}
      unit: {type: string}
    oneOf:
      - required: [linspace]
      - required: [logspace]
  swept:
    description: "one value, a non-empty list of values, or a grid"
    oneOf:
      - {$ref: "#/$defs/value"}
      - type: array
        minItems: 1
        items: {$ref: "#/$defs/value"}
      - {$ref: "#/$defs/grid"}
properties:
  description: {type: string, description: what the scene is (shown in its plan and table)}
  reference: {type: string, description: the paper or experiment it follows}
  a:
    $ref: "#/$defs/swept"
    description: "the molecular size a, the cut-off of the interactions (a length, e.g. '0.5 nm')"
  liquid:
    type: object
    description: the liquid
    additionalProperties: false
    required: [theta_Y]
    properties:
      name: {type: string, description: "the liquid's name (e.g. glycerol)"}
      gamma: {$ref: "#/$defs/swept", description: "liquid-vapour tension (e.g. '64 mN/m')"}
      theta_Y: {$ref: "#/$defs/swept", description: "Young's angle: '75 deg', or a number in rad"}
      half_width: {$ref: "#/$defs/swept", description: "a 2-D drop's half-width R (e.g. '50 um'), for the output apparent_angle"}
      half_width_over_a: {$ref: "#/$defs/swept", description: "R/a, instead of half_width"}
  solid:
    type: object
    description: "the solid: gamma_SV or gamma_SL, E or softness, h or h_over_a (not both of a pair)"
    additionalProperties: false
    allOf:
      - oneOf: [{required: [gamma_SV]}, {required: [gamma_SL]}]
      - oneOf: [{required: [E]}, {required: [softness]}]
      - not: {required: [h, h_over_a]}
    properties:
      name: {type: string, description: "the solid's name (e.g. silicone gel)"}
      gamma_SV: {$ref: "#/$defs/swept", description: "solid-vapour tension, or a number in units of gamma"}
      gamma_SL: {$ref: "#/$defs/swept", description: "solid-liquid tension, or a number in units of gamma"}
      E: {$ref: "#/$defs/swept", description: "Young's modulus (e.g. '3 kPa'); inf: a rigid solid"}
      softness: {$ref: "#/$defs/swept", description: "gamma/(E a), instead of E"}
      h: {$ref: "#/$defs/swept", description: "layer thickness (e.g. '50 um'); inf (default): a half-space"}
      h_over_a: {$ref: "#/$defs/swept", description: "h/a, instead of h"}
      theta_S: {$ref: "#/$defs/swept", description: "opening angle of a rigid wedge (E: inf), default 180 deg"}
      transmission:
        description: "normal (default) | vectorial, or a list of both"
        oneOf:
          - {enum: [normal, vectorial]}
          - {type: array, minItems: 1, items: {enum: [normal, vectorial]}}
      horizontal_displacement:
        type: boolean
        description: "dft: move the surface by u_x too (default false: heights u_z(x))"
  wants:
    type: object
    description: what the scene wants computed, and how accurately
    additionalProperties: false
    properties:
      outputs:
        description: "angles | corner_angles | profiles (the tip, scales a to 10 a) | ridge (scale gamma/E) | apparent_angle (a drop's, scale R) (default angles)"
        oneOf:
          - {enum: [angles, corner_angles, profiles, ridge, apparent_angle]}
          - {type: array, minItems: 1, items: {enum: [angles, corner_angles, profiles, ridge, apparent_angle]}}
      figures:
        description: "angles_vs_softness | profiles | ridge | apparent_angle (default: from the outputs and the sweeps)"
        oneOf:
          - {enum: [angles_vs_softness, profiles, ridge, apparent_angle]}
          - {type: array, minItems: 1, items: {enum: [angles_vs_softness, profiles, ridge, apparent_angle]}}
      model:
        description: "auto (default) | analytic | dft | continuum | a list of them"
        oneOf:
          - {enum: [auto, analytic, dft, continuum]}
          - {type: array, minItems: 1, items: {enum: [analytic, dft, continuum]}}
      accuracy:
        description: "fast | default | accurate: target error 3e-3, 1e-3, 3e-4 rad on the angles"
        enum: [fast, default, accurate]
