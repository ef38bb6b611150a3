"""Test configuration.

No BLAS thread setting here: the library runs its small dense work with one
BLAS thread by itself and restores the caller's setting afterwards
(bogietrack.threads, docs/performance.md).
"""
