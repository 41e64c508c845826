type: object
additionalProperties: false
required: [source_date_epoch]
properties:
  source_date_epoch:
    description: date stamped into the PDF, seconds since 1970-01-01 UTC
    type: integer
    minimum: 0
    # 9999-12-31T23:59:59Z: the PDF date (D:YYYYMMDDHHmmSS) has four year digits; pdflatex
    # writes a five-digit year beyond it and crashes once the year overflows (1e17 s: SIGSEGV)
    maximum: 253402300799
