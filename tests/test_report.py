"""`bogietrack paper`: the report has every listed figure, embedded, with its
paper-against-model table, and the result files it links to exist."""

import base64
import html.parser

import pytest

import bogietrack as bt
from bogietrack.cli import main
from bogietrack.studies import PAPER_FIGURES


class _Parser(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.ids, self.imgs, self.links, self.rows = set(), {}, [], {}
        self._table, self._cells, self._in_td = None, [], False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        if tag == "img":
            self.imgs[a.get("id")] = a.get("src", "")
        if tag == "a" and not a.get("href", "#").startswith("#"):
            self.links.append(a["href"])
        if tag == "table":
            self._table = a.get("id")
            self.rows[self._table] = []
        if tag == "tr":
            self._cells = []
        if tag == "td":
            self._in_td = True
            self._cells.append("")

    def handle_endtag(self, tag):
        if tag == "td":
            self._in_td = False
        if tag == "tr" and self._table and self._cells:
            self.rows[self._table].append(self._cells)

    def handle_data(self, data):
        if self._in_td:
            self._cells[-1] += data


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("paper")
    # "smoke" is the test-only level; --quick (the README's command) runs the same code longer
    assert main(["paper", "--out", str(out), "--level", "smoke", "-q"]) == 0
    p = _Parser()
    p.feed((out / "report.html").read_text())
    return out, p


@pytest.mark.parametrize("n", sorted(PAPER_FIGURES))
def test_every_figure_and_table_is_in_the_report(report, n):
    out, p = report
    assert f"fig{n}" in p.ids and f"table{n}" in p.ids
    src = p.imgs.get(f"img{n}", "")
    assert src.startswith("data:image/png;base64,")
    png = base64.b64decode(src.split(",", 1)[1])
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 5000
    rows = p.rows[f"table{n}"]
    with_paper = [r for r in rows if r[1] not in ("\u2013", "")]
    assert with_paper, f"Fig. {n}: no row with a paper value"
    assert all(len(r) == 6 and r[2] not in ("", "\u2013") for r in with_paper)


def test_linked_result_files_exist_and_load(report):
    out, p = report
    assert p.links and all((out / f).is_file() for f in p.links)
    npz = [f for f in p.links if f.endswith(".npz")]
    assert len(npz) >= 10
    res = bt.load(out / npz[-1])
    assert res.meta["bogietrack_version"] == bt.__version__ and res.meta["settings"]


def test_report_numbers_come_from_the_model(report):
    """Spot checks against independent values: the presets' static stiffness and f1."""
    out, p = report
    soft = p.rows["table2"][0]
    assert soft[1] == "8.2e+07" and abs(float(soft[2]) / 0.82e8 - 1) < 0.01
    f1 = next(r for r in p.rows["table6"] if r[0] == "f1")
    assert abs(float(f1[2]) - 4.441) < 0.01


@pytest.mark.parametrize("n", [9, 10])
def test_straight_track_slip_line_rows(report, n):
    """Figs. 9, 10: the predominant slip line in both readings of the resultant slip."""
    out, p = report
    rows = [r for r in p.rows[f"table{n}"] if r[0].startswith("predominant slip line")]
    assert len(rows) == 2 and all(r[1] == "2 Omega/2pi" for r in rows)
    assert all(r[2] in ("Omega/2pi", "2 Omega/2pi", "v0/l_s") for r in rows)
