"""The one interval of avlogs: a stratified cluster bootstrap, vectorised.

Episodes started on one grid are not independent, nor are the frames of one flight
(DESIGN.md section 8), so every interval avlogs reports resamples **clusters** (flights
or grid scans), never episodes or frames. The resampling is **stratified by class**:
each draw takes, within every class, as many of that class's clusters as it has, with
replacement, so every draw keeps the data set's class balance. A draw is a row of
integer multiplicity weights over the clusters (:func:`bootstrap_weights`); a ratio
statistic (correct over episodes, improved over moves) is then ``weights @ num /
weights @ den`` for all draws at once (:func:`ratio_draws`), and the interval is the
percentile interval of those draws (:func:`percentile_interval`).

The draws depend only on the set of cluster ids, their strata and the seed (not on the
order of rows or columns), so two calls on the same flights with the same ``n_boot``
and ``seed`` use the same draws: the main accuracy table, the threshold sweep and
``offline.json`` agree exactly where they measure the same thing, and a paired
difference of two modes uses one set of draws for both.

An interval needs a stratum (class) with at least two clusters: with one cluster in all,
or one per class, every draw is the data itself, there is no cluster-to-cluster
variation to resample, and the interval is undefined, ``(nan, nan)`` (``null`` in the
JSON that :func:`avlogs.io.jsonutil.dumps_strict` writes). Beside a stratum with several
clusters, a stratum with a single cluster is fine: every draw takes that cluster once.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Final

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike, NDArray

from avlogs.errors import EvalError

__all__ = [
    "DEFAULT_LEVEL",
    "DEFAULT_N_BOOT",
    "Clusters",
    "bootstrap_ratio",
    "bootstrap_weights",
    "build_clusters",
    "check_bootstrap_args",
    "difference_interval",
    "percentile_interval",
    "ratio_draws",
    "ratio_interval",
    "resampled_clusters",
]

#: Bootstrap draws of every interval unless told otherwise.
DEFAULT_N_BOOT: Final = 2000
#: Coverage of every interval unless told otherwise.
DEFAULT_LEVEL: Final = 0.95


@dataclass(frozen=True, slots=True, eq=False)
class Clusters:
    """Rows of a table grouped into clusters (flights), each with its stratum (class).

    Attributes:
        ids: (K,) the cluster ids, sorted.
        strata: (K,) the stratum of each cluster (its most frequent row stratum).
        codes: int64 (N,) the cluster index (into ``ids``) of each row.
    """

    ids: NDArray[np.object_]
    strata: NDArray[np.object_]
    codes: NDArray[np.int64]

    def __len__(self) -> int:
        """Number of clusters K."""
        return int(self.ids.shape[0])

    def sums(self, values: ArrayLike) -> NDArray[np.float64]:
        """Sum per-row ``values`` (N,) into per-cluster totals (K,)."""
        v = np.asarray(values, dtype=np.float64)
        if v.shape != self.codes.shape:
            raise EvalError(
                f"Got {v.shape[0] if v.ndim else 'a scalar'} values for {self.codes.shape[0]}"
                " rows; pass one value per row of the clustered table."
            )
        return np.bincount(self.codes, weights=v, minlength=len(self)).astype(np.float64)

    def weights(self, *, n_boot: int = DEFAULT_N_BOOT, seed: int = 0) -> NDArray[np.int64]:
        """The stratified draws over these clusters, (n_boot, K); see :func:`bootstrap_weights`."""
        return bootstrap_weights(self.ids, self.strata, n_boot=n_boot, seed=seed)


def check_bootstrap_args(n_boot: int, level: float = DEFAULT_LEVEL, seed: int = 0) -> None:
    """Raise :class:`EvalError` unless ``n_boot >= 1``, ``0 < level < 1`` and ``seed >= 0``.

    Raises:
        EvalError: One of them is out of range or of the wrong type.
    """
    if isinstance(n_boot, bool) or not isinstance(n_boot, int | np.integer) or n_boot < 1:
        raise EvalError(f"n_boot must be an integer >= 1, got {n_boot!r}; pass e.g. 2000.")
    if isinstance(level, bool) or not isinstance(level, float | int) or not 0 < level < 1:
        raise EvalError(f"level must be a number in (0, 1), got {level!r}; pass e.g. 0.95.")
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise EvalError(f"seed must be an integer >= 0, got {seed!r}.")


def build_clusters(clusters: ArrayLike, strata: ArrayLike | None = None) -> Clusters:
    """Group rows by cluster id, giving each cluster the stratum most of its rows have.

    Args:
        clusters: (N,) the cluster (flight) id of each row.
        strata: (N,) the stratum (class label) of each row; ``None`` for one stratum.
            A cluster whose rows have several strata (frames of one flight labelled
            differently) takes the most frequent, ties going to the first in sorted
            order.

    Returns:
        The clusters, ids sorted.

    Raises:
        EvalError: No rows, a missing id, or ``strata`` of another length.
    """
    c = pd.Series(np.asarray(clusters, dtype=object))
    if c.empty:
        raise EvalError("No rows to cluster; pass a table with at least one row.")
    if c.isna().any():
        raise EvalError(
            f"{int(c.isna().sum())} rows have no cluster (flight) id; fill the flight column."
        )
    codes, ids = pd.factorize(c, sort=True)
    if strata is None:
        s_codes = np.zeros(len(c), dtype=np.int64)
        s_names = np.array([None], dtype=object)
    else:
        s = pd.Series(np.asarray(strata, dtype=object))
        if len(s) != len(c):
            raise EvalError(
                f"Got {len(s)} strata for {len(c)} rows; pass one stratum (label) per row."
            )
        s_codes, s_uniques = pd.factorize(s.fillna("<none>"), sort=True)
        s_names = np.asarray(s_uniques, dtype=object)
    counts = np.zeros((len(ids), len(s_names)), dtype=np.int64)
    np.add.at(counts, (codes, s_codes), 1)
    return Clusters(
        ids=np.asarray(ids, dtype=object),
        strata=s_names[counts.argmax(axis=1)],
        codes=np.asarray(codes, dtype=np.int64),
    )


def bootstrap_weights(
    clusters: ArrayLike,
    strata: ArrayLike | None = None,
    *,
    n_boot: int = DEFAULT_N_BOOT,
    seed: int = 0,
) -> NDArray[np.int64]:
    """Draw stratified cluster-bootstrap multiplicities, all draws at once.

    Within each stratum, each draw takes as many clusters as the stratum has, uniformly
    with replacement; the weight of a cluster is how often it was taken. One generator,
    ``numpy.random.default_rng(seed)``, visits the strata in sorted order; for a stratum
    of n clusters (in sorted id order) it draws the positions of all draws at once,
    ``integers(0, n, size=(n_boot, n))``. So the draws depend only on the set of
    (cluster, stratum) pairs, ``n_boot`` and the seed, not on the order of the input.

    Args:
        clusters: (K,) distinct cluster ids (flights).
        strata: (K,) the stratum (class) of each cluster; ``None`` for one stratum.
        n_boot: Number of draws.
        seed: Seed of the generator.

    Returns:
        int64 (n_boot, K): rows are draws, columns the clusters in the order given; each
        row sums to K, and within a stratum to the stratum's size.

    Raises:
        EvalError: Repeated cluster ids, ``strata`` of another length, or a bad
            ``n_boot`` or ``seed``.
    """
    check_bootstrap_args(n_boot, DEFAULT_LEVEL, seed)
    ids = pd.Series(np.asarray(clusters, dtype=object))
    if ids.duplicated().any():
        dup = sorted(ids[ids.duplicated()].astype(str).unique())[:5]
        raise EvalError(
            f"Cluster ids must be distinct, but {dup} repeat; pass each flight once"
            " (build_clusters groups table rows)."
        )
    k = len(ids)
    st = (
        pd.Series(np.zeros(k, dtype=np.int64))
        if strata is None
        else pd.Series(np.asarray(strata, dtype=object))
    )
    if len(st) != k:
        raise EvalError(f"Got {len(st)} strata for {k} clusters; pass one stratum per cluster.")
    id_rank = pd.factorize(ids, sort=True)[0]
    st_codes = pd.factorize(st.fillna("<none>"), sort=True)[0]
    rng = np.random.default_rng(int(seed))
    weights = np.zeros((n_boot, k), dtype=np.int64)
    rows = np.arange(n_boot)[:, None]
    for code in range(int(st_codes.max()) + 1 if k else 0):
        members = np.flatnonzero(st_codes == code)
        members = members[np.argsort(id_rank[members], kind="stable")]
        n = len(members)
        pick = rng.integers(0, n, size=(n_boot, n))
        counts = np.bincount((pick + rows * n).ravel(), minlength=n_boot * n)
        weights[:, members] = counts.reshape(n_boot, n)
    return weights


def ratio_draws(
    weights: NDArray[np.int64], numerator: ArrayLike, denominator: ArrayLike
) -> NDArray[np.float64]:
    """The ratio ``sum(num) / sum(den)`` in every draw: ``(weights @ num) / (weights @ den)``.

    Args:
        weights: (n_boot, K) from :func:`bootstrap_weights`.
        numerator: (K,) per-cluster totals (e.g. correct episodes per flight).
        denominator: (K,) per-cluster totals (e.g. episodes per flight).

    Returns:
        float64 (n_boot,); NaN for a draw whose denominator is 0.
    """
    w = np.asarray(weights, dtype=np.float64)
    num, den = np.asarray(numerator, np.float64), np.asarray(denominator, np.float64)
    if num.shape != (w.shape[1],) or den.shape != num.shape:
        raise EvalError(
            f"Weights cover {w.shape[1]} clusters but the totals have shapes {num.shape} and"
            f" {den.shape}; pass one numerator and one denominator per cluster."
        )
    top, bottom = w @ num, w @ den
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(bottom != 0, top / np.where(bottom != 0, bottom, 1.0), np.nan)


def percentile_interval(
    draws: ArrayLike, *, level: float = DEFAULT_LEVEL, n_clusters: int | None = None
) -> tuple[float, float]:
    """Percentile interval of bootstrap ``draws`` (NaN draws left out).

    Args:
        draws: (n_boot,) the statistic in each draw.
        level: Coverage, e.g. 0.95 for the 2.5 and 97.5 percentiles.
        n_clusters: Clusters the draws resampled (:func:`resampled_clusters` of their
            weights, not the number of clusters: one per class resamples none); below 2
            the interval is undefined.

    Returns:
        ``(low, high)``, or ``(nan, nan)`` with fewer than 2 clusters or no finite draw.
    """
    check_bootstrap_args(1, level)
    d = np.asarray(draws, dtype=np.float64)
    d = d[np.isfinite(d)]
    if (n_clusters is not None and n_clusters < 2) or d.size == 0:
        return float("nan"), float("nan")
    alpha = (1 - level) / 2
    low, high = np.quantile(d, [alpha, 1 - alpha])
    return float(low), float(high)


def ratio_interval(
    weights: NDArray[np.int64],
    numerator: ArrayLike,
    denominator: ArrayLike,
    *,
    level: float = DEFAULT_LEVEL,
) -> tuple[float, float]:
    """Percentile interval of ``sum(num) / sum(den)`` over the draws in ``weights``.

    Returns:
        ``(low, high)``; ``(nan, nan)`` when no stratum has 2 clusters.
    """
    draws = ratio_draws(weights, numerator, denominator)
    return percentile_interval(draws, level=level, n_clusters=resampled_clusters(weights))


def difference_interval(
    weights: NDArray[np.int64],
    a: tuple[ArrayLike, ArrayLike],
    b: tuple[ArrayLike, ArrayLike],
    *,
    level: float = DEFAULT_LEVEL,
) -> tuple[float, float]:
    """Paired interval of ratio ``a`` minus ratio ``b``, both over the same draws.

    Args:
        weights: (n_boot, K) draws over the clusters both ratios share.
        a: (numerator, denominator) per cluster of the first ratio.
        b: The same for the second.
        level: Coverage.

    Returns:
        ``(low, high)``; ``(nan, nan)`` when no stratum has 2 clusters.
    """
    draws = ratio_draws(weights, *a) - ratio_draws(weights, *b)
    return percentile_interval(draws, level=level, n_clusters=resampled_clusters(weights))


def resampled_clusters(weights: NDArray[np.int64]) -> int:
    """Return how many clusters the draws in ``weights`` really resample.

    Every interval, whatever its statistic, passes this to :func:`percentile_interval`,
    so all follow one rule: 0 when every draw is the same (one cluster in all, or one per
    stratum), so the interval is undefined; else all K of them.

    Args:
        weights: (n_boot, K) from :func:`bootstrap_weights`.
    """
    w = np.asarray(weights)
    if w.ndim != 2 or w.shape[0] == 0 or not (w != w[:1]).any():
        return 0
    return int(w.shape[1])


def bootstrap_ratio(
    clusters: ArrayLike,
    strata: ArrayLike | None,
    numerator: ArrayLike,
    denominator: ArrayLike | None = None,
    *,
    n_boot: int = DEFAULT_N_BOOT,
    seed: int = 0,
    level: float = DEFAULT_LEVEL,
) -> tuple[float, float]:
    """Interval of ``sum(numerator) / sum(denominator)`` over table rows, in one call.

    Rows are grouped into clusters (:func:`build_clusters`), their values summed per
    cluster, and the clusters resampled within strata (:func:`bootstrap_weights`).

    Args:
        clusters: (N,) cluster (flight) id of each row.
        strata: (N,) stratum (class label) of each row, or ``None``.
        numerator: (N,) per-row numerator, e.g. ``correct`` as 0/1.
        denominator: (N,) per-row denominator; ``None`` counts rows (a mean).
        n_boot: Number of draws.
        seed: Seed of the draws.
        level: Coverage.

    Returns:
        ``(low, high)``; ``(nan, nan)`` when no stratum has 2 clusters.

    Raises:
        EvalError: No rows, values of another length, or bad bootstrap arguments.
    """
    check_bootstrap_args(n_boot, level, seed)
    groups = build_clusters(clusters, strata)
    num = groups.sums(numerator)
    den = groups.sums(np.ones(groups.codes.shape) if denominator is None else denominator)
    return ratio_interval(groups.weights(n_boot=n_boot, seed=seed), num, den, level=level)
