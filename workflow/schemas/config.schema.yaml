$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  wetsim study configuration. Structure, types, and the ranges of single-valued
  keys (resolution values, time_limit, measure_distance, closure_k) are checked
  here, with the ranges that wetsim.cases.resolution and wetsim.cases.validation enforce;
  every value of a swept key (a list or a generated grid), and cross-field
  rules (gamma_SL = gamma_SV - cos theta_Y > 0, core < extent, the dft's
  softness range) are checked by wetsim.studies.grid when the cases are expanded.
  Alternatives are written with if/then rather than oneOf, so that an error
  names the offending key or value.
type: object
additionalProperties: false
required: [studies, figures, tables]
$defs:
  # array keywords apply to a list only, object keywords to a grid only; a number may be
  # written as text ('inf', '1e3'), as in a case
  number_or_grid:
    description: "a number, a list of numbers, or {linspace|logspace: [start, stop, num]}"
    type: [number, string, array, object]
    if: {type: string}
    then: {$ref: "#/$defs/number"}
    minItems: 1
    items: {$ref: "#/$defs/number"}
    additionalProperties: false
    minProperties: 1
    maxProperties: 1
    properties:
      linspace: {$ref: "#/$defs/triple"}
      logspace: {$ref: "#/$defs/triple"}
  choice_or_list:
    description: one name, or a non-empty list of names (the values of the choice are given by the user of this definition)
    type: [string, array]
    minItems: 1
  ladder:
    type: array
    minItems: 2
    items: {type: number}
    description: values of one knob, coarsest first, its step shrinking by a constant ratio
  triple:
    type: array
    prefixItems: [{type: number}, {type: number}, {type: integer, minimum: 1}]
    minItems: 3
    maxItems: 3
  time_limit:
    type: integer
    minimum: 1
    description: wall-time limit of one case, s (then the case ends with status time_limit)
  number:
    description: a number, or a number written as text ('inf', '1e3')
    type: [number, string]
    if: {type: string}
    then:
      pattern: "^\\s*[-+]?((\\d+\\.?\\d*|\\.\\d+)([eE][-+]?\\d+)?|\\.?[iI][nN][fF]([iI][nN][iI][tT][yY])?)\\s*$"
  preset:
    enum: [fast, default, accurate, coarse, fine]
    description: "a resolution preset (coarse and fine: the old names of fast and accurate)"
  resolution:
    description: >
      dft: a preset (fast, default, accurate; coarse and fine are the old names
      of fast and accurate), {target_error: rad} (the cheapest setting measured
      by the accuracy-cost study that meets it), or explicit values over a preset
      (ranges of wetsim.cases.resolution.Resolution; core < extent is checked there)
    type: [string, object]
    if: {type: string}
    then: {$ref: "#/$defs/preset"}
    else:
      if: {required: [target_error]}
      then:
        additionalProperties: false
        properties:
          target_error:
            type: number
            exclusiveMinimum: 0
            description: the largest error of the angles wanted, rad
      else:
        additionalProperties: false
        properties:
          preset: {$ref: "#/$defs/preset"}
          spacing_at_line:
            type: number
            exclusiveMinimum: 0
            maximum: 0.5
            description: node spacing at the contact line, a
          growth_ratio:
            type: number
            minimum: 1
            maximum: 2
            description: ratio of consecutive interface spacings beyond the core
          solid_growth_ratio:
            type: number
            exclusiveMinimum: 1
            maximum: 2
            description: ratio of consecutive solid-node spacings, from the ridge's tip and beyond the core (above 1, so that the nodes grow from the tip's spacing)
          solid_spacing_at_line:
            type: number
            exclusiveMinimum: 0
            description: elastic solid, smallest node spacing at the ridge's tip, a (the spacing there is spacing_at_line times the tip's length a/softness over 0.5 a, growing by solid_growth_ratio up to spacing_at_line); the default 1e-6 puts a tenth of the tip at the line up to softness 1e5, 1 or more grades no tip, the nodes of wetsim 0.6.0 (docs/theory.md 7.2.1)
          dft_extent:
            type: number
            minimum: 1
            maximum: 100
            description: elastic solid, DFT stress within this distance of the line, a
          core:
            type: number
            minimum: 0
            exclusiveMaximum: 1.0e+8
            description: arclength of uniform spacing at the line, a (below extent)
          extent:
            type: number
            minimum: 10
            maximum: 1.0e+8
            description: arclength of the last interface node (a straight ray beyond), a
          tolerance:
            type: number
            exclusiveMinimum: 0
            exclusiveMaximum: 1.0e-3
            description: largest residual at convergence (units of the equations)
          max_iterations:
            type: integer
            minimum: 1
            description: Newton iterations before giving up
  study_list:
    description: the studies whose datasets the output reads
    type: array
    minItems: 1
    items: {type: string}
  output_name:
    type: string
    pattern: "^[a-z][a-z0-9_]*$"
    description: the name of a module of wetsim.outputs
  output:
    type: object
    additionalProperties: false
    required: [studies]
    properties: {studies: {$ref: "#/$defs/study_list"}}
  study:
    type: object
    additionalProperties: false
    required: [theta_Y, gamma_SV, substrate]
    properties:
      description: {type: string, description: "what the study is for (shown in its dataset)"}
      models:
        description: "the models to solve each case with: analytic (eqs. 3-8), dft, continuum (docs/theory.md 4.7)"
        $ref: "#/$defs/choice_or_list"
        items: {enum: [analytic, dft, continuum]}
        if: {type: string}
        then: {enum: [analytic, dft, continuum]}
        default: [analytic]
      theta_Y: {$ref: "#/$defs/number_or_grid", description: "Young's angle, rad, in (0, pi)"}
      gamma_SV: {$ref: "#/$defs/number_or_grid", description: "solid-vapour tension / gamma, > 0"}
      resolution: {$ref: "#/$defs/resolution"}
      time_limit: {$ref: "#/$defs/time_limit"}
      measure_distance:
        type: number
        exclusiveMinimum: 0
        default: 1.0
        description: arclength (units of a) of the chords that define the angles
      membrane:
        enum: [linear, exact]
        description: "continuum: the surface's tension linear in its slopes (R1) or exact (R1a)"
      drop:
        type: object
        additionalProperties: false
        required: [half_width]
        description: "a finite 2-D drop (dft or continuum, flat solid; docs/theory.md 4.6, (R8))"
        properties:
          half_width: {$ref: "#/$defs/number_or_grid", description: "half-width / a, in [5, 1e6]"}
      substrate:
        type: object
        required: [kind]
        description: the solid (or liquid) and the values of its keys to sweep
        properties:
          kind:
            enum: [rigid, elastic, liquid]
            description: "rigid: a wedge; elastic: the incompressible layer; liquid: the lens"
        allOf:
          # liquid (the lens, docs/theory.md 4.5) takes no other key: wetsim.studies.grid refuses
          # softness, h_over_a, transmission and theta_S by name, with the reason
          - if: {properties: {kind: {const: liquid}}}
            then:
              properties:
                kind: {const: liquid}
          - if: {properties: {kind: {const: rigid}}}
            then:
              additionalProperties: false
              properties:
                kind: {const: rigid}
                theta_S: {$ref: "#/$defs/number_or_grid", description: "rigid wedge angle, rad, in (0, pi]"}
          - if: {properties: {kind: {const: elastic}}}
            then:
              additionalProperties: false
              required: [kind, softness]
              properties:
                kind: {const: elastic}
                softness: {$ref: "#/$defs/number_or_grid", description: "gamma/(E a), in [0, inf]"}
                h_over_a: {$ref: "#/$defs/number_or_grid", description: "layer thickness / a, in (1, inf]"}
                transmission:
                  $ref: "#/$defs/choice_or_list"
                  description: how the capillary stress reaches the solid (docs/theory.md 4)
                  items: {enum: [normal, vectorial]}
                  if: {type: string}
                  then: {enum: [normal, vectorial]}
                horizontal_displacement:
                  type: boolean
                  description: "dft: move the surface by u_x too (default false: heights u_z(x), the paper's model; true with neo_hookean)"
                elasticity:
                  enum: [linear, neo_hookean]
                  description: "the solid's law: linear (default, the paper's) or the incompressible neo-Hookean layer at finite strain (dft, finite h_over_a; docs/theory.md 3.5)"
properties:
  scene:
    type: string
    description: a scene file (config/scenes/NAME.yaml) to run instead of the studies
  time_limit: {$ref: "#/$defs/time_limit"}
  convergence:
    type: object
    additionalProperties: false
    required: [cases, ladders]
    description: >
      the accuracy-cost study: each case (a dft case mapping) on a ladder of
      values of each resolution knob, the others at the default preset, and
      at every preset
    properties:
      cases:
        type: object
        description: "case name -> a dft case (as in a case file: theta_Y, gamma_SV, substrate)"
        minProperties: 1
        additionalProperties: {type: object}
        propertyNames: {pattern: "^[A-Za-z0-9_.-]+$"}
      ladders:
        type: object
        description: "knob -> its values, coarsest first; refinement: factors of the default preset's spacings"
        minProperties: 1
        additionalProperties: false
        properties:
          refinement: {$ref: "#/$defs/ladder"}
          spacing_at_line: {$ref: "#/$defs/ladder"}
          growth_ratio: {$ref: "#/$defs/ladder"}
          extent: {$ref: "#/$defs/ladder"}
          solid_growth_ratio: {$ref: "#/$defs/ladder"}
          solid_spacing_at_line: {$ref: "#/$defs/ladder"}
          dft_extent: {$ref: "#/$defs/ladder"}
          tolerance: {$ref: "#/$defs/ladder"}
  closure_k:
    type: number
    exclusiveMinimum: 0
    description: prefactor k of the analytic closure eq. 4 (default 3/(2 pi), Flamant at x = a)
  studies:
    type: object
    description: "study name -> its cases: the Cartesian product of the lists of its keys"
    minProperties: 1
    additionalProperties: {$ref: "#/$defs/study"}
    propertyNames: {pattern: "^[A-Za-z0-9_-]+$"}
  figures:
    type: object
    description: >
      figure name -> the studies it is drawn from; the name is a module of wetsim.outputs
      that draws (checked by workflow/rules/common.smk against the modules present)
    propertyNames: {$ref: "#/$defs/output_name"}
    additionalProperties: {$ref: "#/$defs/output"}
  tables:
    type: object
    description: >
      table name -> the studies it is computed from; the name is a module of wetsim.outputs
      that tabulates (checked by workflow/rules/common.smk against the modules present)
    propertyNames: {$ref: "#/$defs/output_name"}
    additionalProperties: {$ref: "#/$defs/output"}
  targets:
    type: object
    description: >
      target name -> a group of studies that `snakemake --cores 2 NAME` builds, with every
      figure and table that reads one of them
    propertyNames: {pattern: "^[a-z][a-z0-9_]*$"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [studies]
      properties:
        description: {type: string, description: what the target is for}
        studies:
          $ref: "#/$defs/study_list"
          description: the studies of the target
        default:
          type: boolean
          default: true
          description: "false: the target's studies (unless another target keeps them) and every figure and table that reads one of them stay out of the default run"
