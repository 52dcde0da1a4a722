"""Evaluation: metrics as pure functions, results tables and the offline evaluation.

:mod:`avlogs.eval.metrics` holds the staged pure functions shared by every mode
(:func:`confusion_matrix`, :func:`accuracy`, :func:`precision_recall`,
:func:`row_normalise`, :func:`wilson_interval`, :func:`classification_table`; matrices
have true classes as rows and predicted classes as columns). :func:`evaluate_offline`
runs a trained CNN on held-out frames (the paper's offline mode) into an
:class:`OfflineResult`, :func:`save_offline` writes its JSON, CSV and figure, and
:mod:`avlogs.eval.figures` draws the paper's Fig. 8 (training curves, confusion matrix).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from avlogs._lazy import attach

if TYPE_CHECKING:
    from avlogs.eval.figures import plot_confusion, plot_training_curves
    from avlogs.eval.metrics import (
        accuracy,
        classification_table,
        confusion_matrix,
        precision_recall,
        row_normalise,
        wilson_interval,
    )
    from avlogs.eval.offline import OfflineResult, evaluate_offline, save_offline

__all__ = [
    "OfflineResult",
    "accuracy",
    "classification_table",
    "confusion_matrix",
    "evaluate_offline",
    "plot_confusion",
    "plot_training_curves",
    "precision_recall",
    "row_normalise",
    "save_offline",
    "wilson_interval",
]

__getattr__, __dir__ = attach(__name__, __file__)
