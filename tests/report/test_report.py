"""Tables, plots, trajectory figure, BEV video and the report builder."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from lcs_sumo.metrics import aggregate
from lcs_sumo.core.records import CommandOutcome, EpisodeResult, Infraction
from lcs_sumo.report import plots, tables


def result(route_id, rc=100.0, infractions=(), scenario="turn_left", events=(), status="Completed"):
    n = 80
    t = np.arange(n) * 0.05
    trace = {"t": t, "x": t * 5.0, "y": np.zeros(n), "yaw": np.zeros(n), "speed": np.full(n, 5.0),
             "accel_lon": np.zeros(n), "accel_lat": np.zeros(n), "yaw_rate": np.zeros(n),
             "command": np.full(n, 4), "route_s": np.linspace(0, 20.0, n), "bg_mean_speed": np.full(n, 10.0),
             "on_route_lanes": np.ones(n)}
    return EpisodeResult(route_id=route_id, town="t0", scenario=scenario, status=status, rc=rc,
                         route_length_m=20.0, distance_driven_m=20.0, distance_outside_lanes_m=0.0,
                         infractions=[Infraction(k, 1.0, 1.0, 0.0) for k in infractions], events=list(events),
                         latency_ms=[1.5, 2.5], meta={"held_out": route_id == "r3"}, trace=trace)


def results_df(gammas=(0.1,)):
    ev_ok = [CommandOutcome(0, 1, 1, True, 5.0)]
    ev_bad = [CommandOutcome(0, 1, 2, False, 5.0), CommandOutcome(1, 5, -1, None, 15.0)]
    rows = []
    for seed in (0, 1, 2):
        for rid, scen in (("r1", "turn_left"), ("r2", "cut_in"), ("r3", "roundabout")):
            rows.append(aggregate.row_from_result(result(rid, 50.0, ["agent_blocked"], scen, ev_bad,
                                                         "Failed: agent_blocked"), "none", seed, {}))
            for g in gammas:
                inf = ["collision_vehicle"] if (rid == "r2" and seed == 0) else []
                rows.append(aggregate.row_from_result(result(rid, 100.0, inf, scen, ev_ok), "lcs", seed, {"gamma": g}))
                rows.append(aggregate.row_from_result(result(rid, 90.0, [], scen, ev_ok), "lcs_uncond", seed,
                                                      {"gamma": g}))
    return pd.DataFrame(rows)


def test_main_table_rows_and_formats(tmp_path):
    df = results_df()
    summary = aggregate.summarize(df)
    written = tables.write_tables(df, summary, tmp_path)
    names = {p.name for p in written}
    for name in ("main", "latency", "adherence", "abilities", "towns", "scenarios", "ablation_base", "paired"):
        assert {f"{name}.md", f"{name}.tex", f"{name}.csv"} <= names
    md = (tmp_path / "tables" / "main.md").read_text()
    assert "INCOMPLETE" not in md and "comfort mode: physical" in md
    # lcs: seed 0 DS (100 + 60 + 100)/3 = 86.67, seeds 1-2 100 -> mean 95.56 ± 7.70
    lcs_line = next(line for line in md.splitlines() if line.startswith("| LCS |"))
    assert "95.56 ± 7.70" in lcs_line and "88.89 ± 19.25" in lcs_line
    tex = (tmp_path / "tables" / "main.tex").read_text()
    assert "95.56$\\pm$7.70" in tex and "\\begin{tabular}" in tex and "\\uparrow" in tex
    csv = pd.read_csv(tmp_path / "tables" / "main.csv")
    assert list(csv["variant"]) == ["none", "lcs", "lcs_uncond"]
    assert csv.loc[csv.variant == "none", "ds"].item() == pytest.approx(50.0)
    adh = (tmp_path / "tables" / "adherence.md").read_text()
    assert "| LCS | 100.0 (9) |" in adh and "0.0 (9)" in adh


def test_ablation_table_only_present_rows_and_gammas():
    df = results_df(gammas=(0.1, 0.3))
    t = tables.ablation_table(aggregate.complete_frame(df))
    assert t.columns == ["Steering setting", "γ=0.1 DS", "γ=0.1 SR", "γ=0.3 DS", "γ=0.3 SR"]
    assert [r[0] for r in t.rows] == ["z_uncond + γΔ_cmd", "z_cond + γΔ_cmd (LCS)"]
    only = tables.ablation_table(aggregate.complete_frame(df[df.variant == "lcs"]))
    assert len(only.rows) == 1
    assert tables.ablation_table(aggregate.complete_frame(df[df.variant == "none"])) is None


def test_incomplete_header_everywhere(tmp_path):
    df = results_df()
    part = df.iloc[1:]
    summary = json.loads(json.dumps(aggregate.summarize(part, expected=df[["route_id", "variant", "seed"]])))
    assert summary["complete"] is False and summary["missing"] == 1
    tables.write_tables(part, summary, tmp_path)
    head = f"INCOMPLETE: {len(df) - 1} of {len(df)} tasks"
    for ext in ("md", "tex", "csv"):
        assert head in (tmp_path / "tables" / f"main.{ext}").read_text()
    assert pd.read_csv(tmp_path / "tables" / "main.csv", comment="#").shape[0] == 3


def test_paired_table_ci_format():
    df = results_df()
    t = tables.paired_table(aggregate.summarize(df))
    md = tables.to_markdown(t)
    assert "| LCS | No steering (SimLingo-style) | 3 | +45.56 [" in md


def test_plots_written(tmp_path):
    df = results_df(gammas=(0.1, 0.3))
    paths = plots.write_plots(df, tmp_path)
    names = {p.name for p in paths}
    assert {"adherence.png", "sweep_gamma.png"} <= names
    assert any(n.startswith("confusion_lcs") for n in names)
    for p in paths:
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and p.stat().st_size > 5000
    pts = plots.sweep_points(df, "gamma")
    assert set(pts["gamma"]) == {0.1, 0.3}
    with pytest.raises(Exception, match="expected a column"):
        plots.plot_sweep(df, "w", tmp_path / "x.png")


def test_build_report_from_run_folder_csv_roundtrip(tmp_path):
    df = results_df(gammas=(0.1, 0.3))
    part = df.iloc[2:]
    expected = df[["route_id", "variant", "seed"]].copy()
    part.to_csv(tmp_path / "results.csv", index=False)
    (tmp_path / "summary.json").write_text(json.dumps(aggregate.summarize(part, expected)))
    from lcs_sumo.report import build_report

    out = build_report(tmp_path)
    assert (tmp_path / "tables" / "ablation_base.md").is_file()
    assert (tmp_path / "plots" / "sweep_gamma.png").stat().st_size > 0
    report = (tmp_path / "REPORT.md").read_text()
    assert "INCOMPLETE: " in report and "| LCS [gamma=0.3] |" in report
    assert len(out["tables"]) >= 24
    # the rebuilt main table agrees with the summary it was given
    csv = pd.read_csv(tmp_path / "tables" / "main.csv", comment="#")
    s = json.loads((tmp_path / "summary.json").read_text())
    for _, r in csv.iterrows():
        assert r["ds"] == pytest.approx(s["variants"][r["variant"]]["ds"])


def test_report_cli_errors_and_rebuild(tmp_path):
    from lcs_sumo.cli import main_guard
    from lcs_sumo.tools.report import main

    assert main_guard(main, ["--run", str(tmp_path / "nope")]) == 2
    results_df().to_csv(tmp_path / "results.csv", index=False)
    assert main_guard(main, ["--run", str(tmp_path)]) == 0  # no summary.json: summarised from the table
    assert (tmp_path / "tables" / "main.md").is_file()


def bev_frames(n=12):
    frames = []
    for i in range(n):
        bev = np.zeros((8, 96, 96), dtype=np.uint8)
        bev[0, :, 30:66] = 255
        bev[2, 40:48, 44:52] = 255
        bev[7, 80:88, 46:50] = 255
        path = np.stack([np.arange(1.0, 21.0), np.zeros(20)], axis=1)
        frames.append({"bev": bev, "command": 1, "speed": 4.0, "path": path if i % 2 else None, "t": i * 0.05})
    return frames


def test_video_frame_composition_and_file(tmp_path):
    from lcs_sumo.report import video

    img = video.compose_frame(bev_frames()[1])
    assert img.shape == (96 * 3 + video.BANNER_PX, 288, 3) and img.dtype == np.uint8
    # waypoint at x = 10 m, y = 0 -> row 84 - 20 = 64, col 48 -> pixel centre (145.5, 193.5) at scale 3
    col, row = video.ego_to_pixel(np.array([[10.0, 0.0]]))[0]
    assert (col, row) == (145.5, 193.5)
    assert tuple(img[193, 145]) == (255, 140, 0)
    assert tuple(img[0, 0]) == (0, 0, 0) and tuple(img[0, 100]) == video.CHANNEL_RGB[0]
    out = video.write_video(bev_frames(), tmp_path / "ep.mp4")
    assert out.stat().st_size > 0
    assert out.suffix in (".webm", ".mp4", ".gif")  # VP8 WebM first: Chromium plays it
    if out.suffix != ".gif":
        assert video.video_frame_count(out) == 12
    with pytest.raises(Exception, match="expected a BEV"):
        video.compose_frame({"bev": np.zeros((7, 96, 96), np.uint8)})


def test_trajectory_over_real_net(tmp_path):
    from lcs_sumo.paths import networks_dir
    from lcs_sumo.report import trajectory

    nets = sorted(networks_dir().glob("*.net.xml"))
    if not nets:
        pytest.skip("no committed network yet")
    net = trajectory._read_net(nets[0])
    edge = next(e for e in net.getEdges(withInternal=False))
    poly = np.asarray(edge.getLanes()[0].getShape())[:, :2]
    xy = np.linspace(poly[0], poly[-1], 40) + np.array([0.0, 1.5])
    trace = {"x": xy[:, 0], "y": xy[:, 1], "t": np.arange(40) * 0.05}
    infr = [Infraction("collision_vehicle", 1.0, float(xy[20, 0]), float(xy[20, 1]))]
    out = trajectory.plot_trajectory(nets[0], poly, trace, infr, tmp_path / "traj.png", title="t")
    assert out.read_bytes()[:4] == b"\x89PNG" and out.stat().st_size > 5000
    assert len(trajectory.lane_shapes(net)) > len(trajectory.lane_shapes(net, (poly[0, 0], poly[0, 1],
                                                                                poly[0, 0] + 1, poly[0, 1] + 1)))


def test_gif_fallback_and_runner_media_adapter(tmp_path):
    from PIL import Image

    from lcs_sumo.paths import networks_dir
    from lcs_sumo.report import media

    gif = media.write_video(bev_frames(5), tmp_path / "ep.gif")
    assert gif.suffix == ".gif" and Image.open(gif).n_frames == 5
    net_path = networks_dir() / "grid_tls.net.xml"
    if not net_path.is_file():
        pytest.skip("grid_tls network not built")
    from lcs_sumo.routes.plan import load_net
    from lcs_sumo.routes.suite import RouteSpec

    net = load_net(net_path)
    edge = next(e for e in net.getEdges(withInternal=False) if any(o.getFunction() == "" for o in e.getOutgoing()))
    nxt = next(o for o in edge.getOutgoing() if o.getFunction() == "")
    spec = RouteSpec(route_id="x", town="grid_tls", edges=(edge.getID(), nxt.getID()), scenario="turn_left",
                     density="light", seed=0, split="eval")
    xy = spec.plan().polyline_m
    res = result("x", 40.0, ["route_deviation"], status="Failed: route_deviation")
    res.trace = {"x": xy[:, 0], "y": xy[:, 1] + 0.5, "t": np.arange(len(xy)) * 0.1}
    out = media.plot_trajectory(res, spec, tmp_path / "traj.png")
    assert out.stat().st_size > 5000


def test_video_paints_channels_in_order_for_every_preset():
    """The v1 raster is painted channel 0..7 in order (later on top); a 10-channel frame is
    read as the nav preset; an unknown channel count is an error."""
    import cv2

    from lcs_sumo.report import video

    rng = np.random.default_rng(3)
    bev = (rng.random((8, 96, 96)) < 0.3).astype(np.uint8) * 255
    painted = np.zeros((96, 96, 3), np.uint8)
    for k, rgb in enumerate(video.CHANNEL_RGB):
        painted[bev[k] > 0] = rgb
    img = video.compose_frame({"bev": bev, "command": 1, "speed_mps": 0.0})
    expect = cv2.resize(painted, (288, 288), interpolation=cv2.INTER_NEAREST)
    assert np.array_equal(img[:288], expect)
    from lcs_sumo.observe.bev import OBSERVATION_PRESETS

    nav = OBSERVATION_PRESETS["nav"]
    bev10 = np.zeros((len(nav), 96, 96), np.uint8)
    bev10[nav.index("motion"), 10, 10] = 255
    bev10[nav.index("ego"), 10, 10] = 255  # painted later: on top
    bev10[nav.index("lanes_ego_dir"), 50, 50] = 255
    img = video.compose_frame({"bev": bev10, "command": 1, "speed_mps": 0.0}, scale=1)
    assert tuple(img[10, 10]) == video.NAME_RGB["ego"]
    assert tuple(img[50, 50]) == video.NAME_RGB["lanes_ego_dir"]
    with pytest.raises(Exception, match="channels are known"):
        video.compose_frame({"bev": np.zeros((9, 96, 96), np.uint8)})


def test_trajectory_labels_do_not_overlap_and_the_legend_names_what_is_drawn(tmp_path):
    import cv2

    from lcs_sumo.paths import networks_dir
    from lcs_sumo.report import trajectory

    sizes = [(80, 12)] * 5
    spots = trajectory.place_labels([(100, 100)] * 5, sizes, (0, 0, 400, 400))
    boxes = [(x, y - h, x + w, y) for (x, y), (w, h) in zip(spots, sizes)]
    assert all(not (a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3])
               for i, a in enumerate(boxes) for b in boxes[i + 1:])
    assert all(0 <= b[0] and b[2] <= 400 and 0 <= b[1] and b[3] <= 400 for b in boxes)

    events = [CommandOutcome(0, 1, 1, True, 5.0, x_m=3.0, y_m=0.0),
              CommandOutcome(1, 2, -1, None, 9.0, x_m=6.0, y_m=0.0)]
    infr = [Infraction("collision_vehicle", 1.0, 2.0, 0.0), Infraction("red_light", 2.0, 2.5, 0.0),
            Infraction("collision_vehicle", 3.0, 2.2, 0.0)]
    assert trajectory.label_groups(infr) == [("collision_vehicle", (2.0, 0.0), 2),
                                             ("red_light", (2.5, 0.0), 1)]
    entries = trajectory.legend_entries(infr, events)
    assert [e[0] for e in entries] == ["planned route", "driven (start yellow, end red)",
                                       "command followed", "command not reached",
                                       "collision_vehicle", "red_light"]
    net = sorted(networks_dir().glob("*.net.xml"))[0]
    lane = next(e for e in trajectory._read_net(net).getEdges(withInternal=False)).getLanes()[0]
    poly = np.asarray(lane.getShape())[:, :2]
    xy = np.linspace(poly[0], poly[-1], 40)
    infr = [Infraction(k, 1.0, float(xy[20, 0]), float(xy[20, 1])) for k in ("collision_vehicle",
                                                                            "red_light")]
    bare = trajectory.plot_trajectory(net, poly, {"x": xy[:, 0], "y": xy[:, 1]}, [], tmp_path / "a.png")
    full = trajectory.plot_trajectory(net, poly, {"x": xy[:, 0], "y": xy[:, 1]}, infr, tmp_path / "b.png")
    a, b = cv2.imread(str(bare)), cv2.imread(str(full))
    assert b.shape[0] >= a.shape[0] and a.shape[1] == b.shape[1]
    band = b[-trajectory._LEGEND_ROW_PX * 2:]  # the legend band draws each infraction's colour
    for kind in ("collision_vehicle", "red_light"):
        assert (band == np.array(trajectory._colour(kind), np.uint8)).all(axis=2).any(), kind


def test_adherence_points_carry_n_cis_and_not_reached():
    frame = aggregate.complete_frame(results_df())
    pts = plots.adherence_points(frame).set_index(["label", "command"])
    left = pts.loc[("lcs", "LEFT")]
    assert left["adherence"] == 100.0 and left["n"] == 9 and left["routes"] == 3
    assert left["ci_lo"] == pytest.approx(100.0) and left["ci_hi"] == pytest.approx(100.0)
    assert np.isnan(pts.loc[("lcs", "CHANGELANELEFT"), "adherence"])  # never reached: no 0%
    assert pts.loc[("none", "LEFT"), "adherence"] == 0.0 and pts.loc[("none", "LEFT"), "n"] == 9


def test_paired_routes_broke_and_fixed_and_the_small_sample_caveat(tmp_path):
    df = results_df()
    flip = (df["variant"] == "lcs") & (df["route_id"] == "r1")
    df.loc[flip, ["success", "ds"]] = [0, 10.0]  # steering broke r1 ...
    df.loc[(df["variant"] == "none") & (df["route_id"] == "r1"), ["success", "ds"]] = [1, 100.0]
    frame = aggregate.complete_frame(df)
    from lcs_sumo.report import paired

    out = paired.route_outcomes(frame).set_index(["label", "route_id"])
    assert out.loc[("lcs", "r1"), "change"] == "broke"  # ... and fixed r2 and r3
    assert out.loc[("lcs", "r2"), "change"] == "fixed" and out.loc[("lcs", "r3"), "change"] == "fixed"
    t = tables.paired_routes_table(frame)
    md = tables.to_markdown(t)
    assert "| LCS | r1 | broke | 100.0 | 10.0 |" in md and "| LCS | r2 | fixed |" in md
    assert paired.plot_paired_ds(paired.route_outcomes(frame), tmp_path / "p.png").stat().st_size > 5000
    note = tables.paired_table(aggregate.summarize(df)).notes
    assert note == ["Caution: CIs over 3 route(s), fewer than 20; a bootstrap over so few routes "
                    "understates the uncertainty."]


def test_plot_labels_are_the_tables_labels_and_count_ticks_are_integers(tmp_path):
    import matplotlib.figure

    df = results_df()

    captured: dict = {}
    orig = plots._save

    def keep(fig: matplotlib.figure.Figure, out):
        captured["fig"] = fig
        return orig(fig, out)

    plots._save = keep
    try:
        plots.plot_adherence(df, tmp_path / "a.png")
        ax = captured["fig"].axes[0]
        assert [t.get_text() for t in ax.get_xticklabels()] == list(aggregate.CMD_NAMES)
        assert [t.get_text() for t in ax.get_legend().get_texts()] == [
            tables.display_name(lab) for lab in ("none", "lcs", "lcs_uncond")]
        assert any(t.get_text() == "not reached" for t in ax.texts)
        plots.plot_confusion(np.ones((6, 8), int) * 3, "t", tmp_path / "c.png")
        bar = captured["fig"].axes[1]
        assert all(float(t).is_integer() for t in bar.get_yticks())
    finally:
        plots._save = orig
