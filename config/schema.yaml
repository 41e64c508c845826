# JSON Schema of config/config.yaml: one block per stage, each in config/schema/<stage>.yaml.
$schema: "https://json-schema.org/draft/2020-12/schema"
type: object
additionalProperties: false
# Every block listed under properties is required (pipeline.configcheck).
properties:
  report: {$ref: "schema/report.yaml"}
  constants: {$ref: "schema/constants.yaml"}
  sizing: {$ref: "schema/sizing.yaml"}
  spin: {$ref: "schema/spin.yaml"}
  imperfection: {$ref: "schema/imperfection.yaml"}
  loads: {$ref: "schema/loads.yaml"}
  booms: {$ref: "schema/booms.yaml"}
  phase: {$ref: "schema/phase.yaml"}
  foil: {$ref: "schema/foil.yaml"}
  members: {$ref: "schema/members.yaml"}
  vibration: {$ref: "schema/vibration.yaml"}
  meteoroids: {$ref: "schema/meteoroids.yaml"}
  pointing: {$ref: "schema/pointing.yaml"}
  trade: {$ref: "schema/trade.yaml"}
