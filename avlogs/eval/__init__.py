"""Evaluation: metrics as pure functions, results tables and the offline evaluation.

:mod:`avlogs.eval.metrics` holds the staged pure functions shared by every mode
(:func:`confusion_matrix`, :func:`accuracy`, :func:`precision_recall`,
:func:`row_normalise`, :func:`wilson_interval`, :func:`classification_table`; matrices
have true classes as rows and predicted classes as columns). :func:`evaluate_offline`
runs a trained CNN on held-out frames (the paper's offline mode) into an
:class:`OfflineResult`, :func:`save_offline` writes its JSON, CSV and figure, and
:mod:`avlogs.eval.figures` draws the paper's Fig. 8 (training curves, confusion matrix).
Every interval comes from :mod:`avlogs.eval.stats`, one vectorised cluster bootstrap
stratified by class (:func:`bootstrap_weights`, :func:`ratio_interval`); on it stand
:func:`accuracy_by_ring` and :func:`seed_spread` (:mod:`avlogs.eval.rings`) and the
per-move analysis :func:`move_effects` and :func:`hurting_moves` (:mod:`avlogs.eval.moves`).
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
    from avlogs.eval.moves import hurting_moves, move_effects
    from avlogs.eval.offline import OfflineResult, evaluate_offline, save_offline
    from avlogs.eval.rings import accuracy_by_ring, ring_lower_edge, seed_spread
    from avlogs.eval.stats import (
        Clusters,
        bootstrap_ratio,
        bootstrap_weights,
        build_clusters,
        difference_interval,
        percentile_interval,
        ratio_draws,
        ratio_interval,
    )

__all__ = [
    "Clusters",
    "OfflineResult",
    "accuracy",
    "accuracy_by_ring",
    "bootstrap_ratio",
    "bootstrap_weights",
    "build_clusters",
    "classification_table",
    "confusion_matrix",
    "difference_interval",
    "evaluate_offline",
    "hurting_moves",
    "move_effects",
    "percentile_interval",
    "plot_confusion",
    "plot_training_curves",
    "precision_recall",
    "ratio_draws",
    "ratio_interval",
    "ring_lower_edge",
    "row_normalise",
    "save_offline",
    "seed_spread",
    "wilson_interval",
]

__getattr__, __dir__ = attach(__name__, __file__)
