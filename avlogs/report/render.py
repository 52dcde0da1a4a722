"""Render the report pages from jinja2 templates: ``report.md`` and ``report.html``.

The numbers come formatted in a :class:`~avlogs.report.page.ReportPage`; the two
templates in ``avlogs/report/templates/`` only lay them out. The HTML template is
autoescaped and embeds its images as ``data:`` URIs, so ``report.html`` is one
self-contained file.
"""

from __future__ import annotations

import base64
from collections.abc import Mapping
from pathlib import Path
from typing import Final

import jinja2

from avlogs.report.page import ReportPage

__all__ = ["data_uri", "render_html", "render_markdown"]

_MARKDOWN_TEMPLATE: Final = "report.md.j2"
_HTML_TEMPLATE: Final = "report.html.j2"

_ENV: Final = jinja2.Environment(
    loader=jinja2.PackageLoader("avlogs.report", "templates"),
    autoescape=jinja2.select_autoescape(enabled_extensions=("html.j2",), default=False),
    trim_blocks=True,
    lstrip_blocks=True,
    keep_trailing_newline=True,
    undefined=jinja2.StrictUndefined,
)


def data_uri(path: Path) -> str:
    """Return the PNG at ``path`` as a ``data:image/png;base64,…`` URI."""
    return "data:image/png;base64," + base64.b64encode(path.read_bytes()).decode("ascii")


def _render(template: str, page: ReportPage, figures: Mapping[str, str]) -> str:
    return _ENV.get_template(template).render(page=page, figures=dict(figures))


def render_markdown(page: ReportPage, figures: Mapping[str, str]) -> str:
    """Render ``report.md``.

    Args:
        page: The formatted report.
        figures: Figure key (``confusions``, ``curves``, ``sweep``, ``moves``,
            ``strip``) to the image's file name beside ``report.md``; absent keys skip
            their section.
    """
    return _render(_MARKDOWN_TEMPLATE, page, figures)


def render_html(page: ReportPage, figures: Mapping[str, str]) -> str:
    """Render the self-contained ``report.html`` (every text autoescaped).

    Args:
        page: The formatted report.
        figures: Figure key (as for :func:`render_markdown`) to the image's ``data:``
            URI (see :func:`data_uri`).
    """
    return _render(_HTML_TEMPLATE, page, figures)
