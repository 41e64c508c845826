type: object
additionalProperties: false
required: [speed_of_light_m_per_s]
properties:
  speed_of_light_m_per_s: {type: number, minimum: 2.9e+8, maximum: 3.1e+8}
