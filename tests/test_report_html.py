"""report.html of a real run (real SUMO + the shipped policy), opened in headless Chromium.

One short smoke run (two routes, two variants, a 15 s time cap, so most routes fail with a
video). Chromium's ``--dump-dom`` gives the DOM after the page's scripts ran: the filters are
driven through the URL fragment the page reads on load, and the videos report whether
Chromium could decode them. Skipped when no ``chromium`` binary is installed
(``apt-get install chromium``).
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlencode

import pandas as pd
import pytest

from lcs_sumo.metrics import aggregate
from lcs_sumo.paths import models_dir, routes_dir

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")

pytestmark = pytest.mark.skipif(not (routes_dir() / "smoke.rou.xml").is_file()
                                or not (models_dir() / "default" / "seed0" / "model.pt").is_file(),
                                reason="routes/smoke.rou.xml or the shipped default model missing")
needs_chromium = pytest.mark.skipif(CHROMIUM is None, reason="no chromium binary on PATH "
                                    "(apt-get install chromium)")


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("html") / "run"
    cmd = [sys.executable, "-m", "lcs_sumo.run", "--routes", "smoke", "--limit", "2", "--seeds", "0",
           "--steering", "none,lcs", "--time-cap-s", "15", "--workers", "2", "--out", str(out),
           "--no-progress"]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    return out


class Dom(HTMLParser):
    """The elements the assertions need: cards, videos, tables' headers, the shown count."""

    def __init__(self, text: str) -> None:
        super().__init__()
        self.cards: list[dict] = []
        self.videos: list[dict] = []
        self.imgs: list[dict] = []
        self.tables: dict[str, list[str]] = {}
        self.count: dict = {}
        self._table: str | None = None
        self._th = False
        self.feed(text)

    def handle_starttag(self, tag: str, attrs: list) -> None:
        a = dict(attrs)
        if tag == "article" and "card" in (a.get("class") or "").split():
            self.cards.append(a)
        elif tag == "video":
            self.videos.append(a)
        elif tag == "img":
            self.imgs.append(a)
        elif tag == "table":
            self._table = a.get("id", "")
            self.tables[self._table] = []
        elif tag == "th":
            self._th = True
        elif a.get("id") == "shown-count":
            self.count = a

    def handle_endtag(self, tag: str) -> None:
        self._th = self._th and tag != "th"

    def handle_data(self, data: str) -> None:
        if self._th and self._table is not None:
            self.tables[self._table].append(data.strip())

    def shown(self) -> list[dict]:
        return [c for c in self.cards if "hidden" not in c]


def chromium(tmp: Path, url: str, *args: str) -> subprocess.CompletedProcess:
    cmd = [CHROMIUM, "--headless", "--disable-gpu", "--no-sandbox", f"--user-data-dir={tmp / 'profile'}",
           "--virtual-time-budget=5000", *args, url]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=180)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc


def dump_dom(tmp: Path, page: Path, fragment: dict | None = None) -> Dom:
    url = page.resolve().as_uri() + ("#" + urlencode(fragment) if fragment else "")
    return Dom(chromium(tmp, url, "--dump-dom").stdout)


@needs_chromium
def test_report_in_headless_chromium(run_dir, tmp_path):
    page = run_dir / "report.html"
    source = page.read_text(encoding="utf-8")
    for external in ('src="http', "src='http", 'href="http', "<link", "@import", "url(http"):
        assert external not in source  # nothing fetched from elsewhere
    df = pd.read_csv(run_dir / "results.csv")
    failed = df[df["success"] == 0].assign(variant=lambda f: aggregate.variant_labels(f))
    assert len(failed) >= 2 and failed["variant"].nunique() == 2  # the run this test needs

    dom = dump_dom(tmp_path, page)
    assert sorted(c["data-task"] for c in dom.cards) == sorted(failed["task_id"])
    assert len(dom.shown()) == len(failed) and dom.count["data-shown"] == str(len(failed))
    for name in ("main", "latency", "adherence", "paired"):
        assert f"table-{name}" in dom.tables, sorted(dom.tables)
    assert "DS ↑" in dom.tables["table-main"] and "ΔDS" in dom.tables["table-paired"]
    assert dom.tables["table-adherence"][1:] == list(aggregate.CMD_NAMES)
    plots = [i for i in dom.imgs if i.get("alt") in {"adherence", "confusion_none", "confusion_lcs"}]
    assert len(plots) == 3 and all(i["src"].startswith("data:image/png;base64,") for i in plots)
    trajectories = [i for i in dom.imgs if i.get("alt", "").startswith("trajectory of ")]
    assert len(trajectories) == len(failed)
    assert all((run_dir / unquote(i["src"])).is_file() for i in trajectories)
    assert len(dom.videos) == len(failed)
    for v in dom.videos:
        assert "controls" in v and (run_dir / unquote(v["src"])).is_file(), v
        # Chromium decoded the container and codec the run wrote (metadata loaded, no error)
        assert "data-video-error" not in v and v.get("data-video-width") == "288", v

    lcs = failed[failed["variant"] == "lcs"]
    only_lcs = dump_dom(tmp_path, page, {"variant": "lcs"})
    assert 0 < len(lcs) < len(failed)
    assert sorted(c["data-task"] for c in only_lcs.shown()) == sorted(lcs["task_id"])
    assert only_lcs.count["data-shown"] == str(len(lcs)) and len(only_lcs.cards) == len(failed)
    status = next(s for s in failed["status"] if ":" in s)  # "Failed: ...": a colon and a space
    both = failed[(failed["status"] == status) & (failed["variant"] == "none")]
    assert 0 < len(both) < len(failed)
    combined = dump_dom(tmp_path, page, {"status": status, "variant": "none"})
    assert sorted(c["data-task"] for c in combined.shown()) == sorted(both["task_id"])
    assert combined.count["data-shown"] == str(len(both))

    shot = tmp_path / "report.png"
    chromium(tmp_path, page.resolve().as_uri(), "--hide-scrollbars", "--window-size=1280,2000",
             f"--screenshot={shot}")
    from PIL import Image

    assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and shot.stat().st_size > 20_000
    assert Image.open(shot).size == (1280, 2000)


def test_incomplete_run_and_escaped_text_through_the_cli(run_dir, tmp_path, capsys):
    """A partial run rebuilt with ``python -m lcs_sumo.report``: INCOMPLETE header, the
    missing task's card absent, markup in route text shown as text."""
    from lcs_sumo.report.__main__ import main

    df = pd.read_csv(run_dir / "results.csv")
    expected = df[list(aggregate.TASK_KEY) + ["policy"]].copy()  # the expert's rows too
    part = df.iloc[1:].copy()
    part.loc[part.index[0], "scenario"] = '<b>cut&in</b> "x"'
    part.to_csv(tmp_path / "results.csv", index=False)
    summary = aggregate.summarize(part, expected=expected)
    (tmp_path / "summary.json").write_text(json.dumps(summary, default=str), encoding="utf-8")
    shutil.copytree(run_dir / "videos", tmp_path / "videos")

    assert main(["--run", str(tmp_path)]) == 0
    assert str(tmp_path / "report.html") in capsys.readouterr().out
    text = (tmp_path / "report.html").read_text(encoding="utf-8")
    assert f"INCOMPLETE: {len(part)} of {len(df)} tasks" in text
    assert text.count('<span class="incomplete-tag">INCOMPLETE') == text.count("<table ")
    assert "<b>cut&in</b>" not in text and "&lt;b&gt;cut&amp;in&lt;/b&gt; &quot;x&quot;" in text
    dom = Dom(text)
    n_failed = int((part["success"] == 0).sum())
    assert len(dom.cards) == n_failed and df["task_id"].iloc[0] not in {c["data-task"] for c in dom.cards}
    assert len(dom.videos) == n_failed  # copied videos found by task id, whatever their suffix
    assert text.count("no trajectory figure") == n_failed  # plots/trajectories not copied
