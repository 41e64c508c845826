# Notes of the foil stage's scored rows (results/foil/reproduced.csv), as Jinja2 templates
# filled from the facts of workflow/studies/foil.py and of the row. The keys name a procedure;
# workflow/studies/foil_derived.py gives each published id the key of the procedure that computed
# its value. Ids without a note are computed as the row's quantity says.
a2-contraction-over-reference: >-
  the source's procedure here: over the reference length, not the loaded extension
a2-effective-load-written: load / width written to the column's significant figures
a7-five-fold-mean: mean of the five transcribed folds
a7-height-resolution: 'all five folds too small to read: resolution'
b2-half-diagonal: half diagonal of the square
b3-flat-area: square less the four catenary cuts
b3-circular-arcs: circular arcs cutting the configured fraction
b2-b1-grams: Table B-1 load
b2-own-grams-newtons: Table B-2's own grams times g
b3-own-grams-load: T/R from Table B-2's own grams
b3-original-area: recorded original area over the square less its catenary cuts
b6-interpolated: interpolated in the printed Table B-3
a7-ocr-alignments-agree: >-
  mean over the {{ survivors }} OCR alignments that reproduce the most other rows; all of them
  agree
a7-ocr-alignments-differ: >-
  the {{ survivors }} OCR alignments that reproduce the most other rows do not all agree (ledger
  foil-a-ocr-alignment)
