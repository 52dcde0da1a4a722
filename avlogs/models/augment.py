"""Training-time augmentation of float batches (DESIGN §8: colour, brightness and flips
are what made the prototype generalise to unseen instances).

Per image: horizontal flip with probability 0.5, brightness gain, contrast around the
image mean, per-channel colour gain, clipped to [0, 1]. Random numbers are drawn from the
caller's generator in the same order whichever parts are on, so the stream of a seeded
epoch does not depend on the config.
"""

from __future__ import annotations

import torch

from avlogs.models.train_config import AugmentConfig

__all__ = ["augment_batch"]


def augment_batch(
    x: torch.Tensor, config: AugmentConfig, generator: torch.Generator
) -> torch.Tensor:
    """Augment a float batch (N, C, H, W) in [0, 1] (see :class:`AugmentConfig`).

    Draws, in this order and always (so the stream does not depend on which parts are
    on): N flip coins, N brightness gains, N contrast gains, N x C colour gains.

    Returns:
        A new tensor, same shape and memory format, values in [0, 1]; ``x`` itself when
        augmentation is disabled (nothing drawn).
    """
    if not config.enabled:
        return x
    n, c = x.shape[0], x.shape[1]
    flip = torch.rand(n, generator=generator) < 0.5
    bright = 1.0 + (torch.rand(n, generator=generator) * 2 - 1) * config.brightness
    contr = 1.0 + (torch.rand(n, generator=generator) * 2 - 1) * config.contrast
    colour = 1.0 + (torch.rand(n, c, generator=generator) * 2 - 1) * config.colour
    out = x
    if config.flip and bool(flip.any()):
        out = torch.where(flip.view(n, 1, 1, 1), out.flip(3), out)
    if config.contrast > 0:
        mean = out.mean(dim=(1, 2, 3), keepdim=True)
        out = (out - mean) * contr.view(n, 1, 1, 1) + mean
    gain = bright.view(n, 1) * (colour if (config.colour > 0 and c > 1) else torch.ones(n, c))
    out = out * gain.view(n, c, 1, 1).to(out.dtype)
    return out.clamp_(0.0, 1.0)
