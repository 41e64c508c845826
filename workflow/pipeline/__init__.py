"""I/O helpers shared by every stage script: deterministic writers, LaTeX, figures, scorecard.

The physics lives in ``lss``; this package only moves results to and from files.
"""

import atexit
import gc

# When a process ends, CPython's last garbage collection walks every object that the imports
# made (numpy, scipy, pandas, matplotlib; Snakemake's own): 0.15-0.2 s of every job and of
# Snakemake's process. Frozen objects are skipped by it; every exit handler still runs, before
# or after the freeze. What a job writes is closed and renamed before it returns, and weakref
# finalizers run at exit anyway, so nothing depends on that collection.
atexit.register(gc.freeze)
