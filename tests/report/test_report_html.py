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
        self.headings: dict[str, str] = {}
        self.captions: list[str] = []
        self._table: str | None = None
        self._heading: str | None = None
        self._caption = False
        self._captioned = False
        self._th = False
        self.feed(text)

    def handle_starttag(self, tag: str, attrs: list) -> None:
        a = dict(attrs)
        if tag == "article" and "card" in (a.get("class") or "").split():
            self.cards.append(a)
        elif tag == "figure":
            self._captioned = False
        elif tag == "figcaption":
            self._captioned = self._caption = True
            self.captions.append("")
        elif tag == "video":
            self.videos.append({**a, "captioned_above": self._captioned})
        elif tag == "img":
            self.imgs.append({**a, "captioned_above": self._captioned})
        elif tag in ("h2", "h3") and a.get("id"):
            self._heading = a["id"]
            self.headings[self._heading] = ""
        elif tag == "table":
            self._table = a.get("id", "")
            self.tables[self._table] = []
        elif tag == "th":
            self._th = True
        elif a.get("id") == "shown-count":
            self.count = a

    def handle_endtag(self, tag: str) -> None:
        self._th = self._th and tag != "th"
        self._caption = self._caption and tag != "figcaption"
        self._heading = None if tag in ("h2", "h3") else self._heading

    def handle_data(self, data: str) -> None:
        if self._caption:
            self.captions[-1] += data
        if self._heading is not None:
            self.headings[self._heading] += data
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
    plots = [i for i in dom.imgs if i.get("alt") in {"adherence", "confusion_none", "confusion_lcs",
                                                      "paired_ds"}]
    assert len(plots) == 4 and all(i["src"].startswith("data:image/png;base64,") for i in plots)
    assert all(i["captioned_above"] for i in plots)  # what each plot shows, above it
    assert "Caution: CIs over 2 route(s), fewer than 20" in source  # the paired table's caveat
    assert any(c.startswith("DS per route of each method against no steering") for c in dom.captions)
    # failed routes and completed routes with an infraction, apart
    completed = failed["status"].str.startswith("Completed")
    groups = {c["data-task"]: c["data-group"] for c in dom.cards}
    assert all(groups[t] == ("infraction" if done else "failed")
               for t, done in zip(failed["task_id"], completed))
    assert dom.headings["failed-routes"] == f"Failed routes ({int((~completed).sum())})"
    assert dom.headings["infraction-routes"] == f"Routes with infractions ({int(completed.sum())})"
    # the scatter's flipped routes are listed when there are any
    from lcs_sumo.report import paired

    flipped = paired.route_outcomes(aggregate.complete_frame(df))
    assert ("table-paired_routes" in dom.tables) == bool((flipped["change"] != "same outcome").any())
    trajectories = [i for i in dom.imgs if i.get("alt", "").startswith("trajectory of ")]
    assert len(trajectories) == len(failed)
    assert all((run_dir / unquote(i["src"])).is_file() and i["captioned_above"] for i in trajectories)
    _assert_trajectory_legends(run_dir, trajectories)
    assert len(dom.videos) == len(failed)
    for v in dom.videos:
        assert "controls" in v and (run_dir / unquote(v["src"])).is_file(), v
        assert v["captioned_above"], v  # the caption sits above the player's controls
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


def _assert_trajectory_legends(run_dir: Path, imgs: list[dict]) -> None:
    """Each trajectory figure's legend band (below the map) holds a swatch in the colour of
    every infraction kind its record has."""
    from types import SimpleNamespace

    import cv2
    import numpy as np

    from lcs_sumo.core.records import Infraction
    from lcs_sumo.report import trajectory

    kinds_seen = 0
    for img in imgs:
        tid = Path(unquote(img["src"])).stem
        record = json.loads((run_dir / "records" / f"{tid}.json").read_text())
        infractions = record["result"]["infractions"]
        events = [SimpleNamespace(**e) for e in record["result"]["events"]]
        infr = [Infraction(i["kind"], i["time_s"], i["x_m"], i["y_m"]) for i in infractions]
        rows = len(trajectory._legend_rows(trajectory.legend_entries(infr, events),
                                           cv2.imread(str(run_dir / unquote(img["src"]))).shape[1]))
        band = cv2.imread(str(run_dir / unquote(img["src"])))[-(10 + trajectory._LEGEND_ROW_PX * rows):]
        for kind in {i.kind for i in infr}:
            assert (band == np.array(trajectory._colour(kind), np.uint8)).all(axis=2).any(), (tid, kind)
            kinds_seen += 1
    assert kinds_seen > 0  # the run this test needs has infractions to show


def test_incomplete_run_and_escaped_text_through_the_cli(run_dir, tmp_path, capsys):
    """A partial run rebuilt with ``python -m lcs_sumo.report``: INCOMPLETE header, the
    missing task's card absent, markup in route text shown as text."""
    from lcs_sumo.tools.report import main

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
