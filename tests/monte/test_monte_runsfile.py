"""runs.csv on disk after a hard kill: ``--resume`` cuts the file back to its last
complete row before appending, so a row cut short never survives as a "complete" one."""

from __future__ import annotations

from rocketsim.monte.runsfile import OrderedWriter, complete_rows, csv_line, open_for_append, rewrite_in_order, scan_runs

COLUMNS = ("index", "seed", "status", "reason", "x")


def _text(rows):
    return csv_line(COLUMNS) + "".join(csv_line(r) for r in rows)


def _resume(path, rows, missing):
    scan = scan_runs(path, COLUMNS, 7, len(rows))
    with open_for_append(path, COLUMNS, appending=True, end=scan.end) as handle:
        writer = OrderedWriter(handle, missing)
        for i in missing:
            writer.add(i, [rows[i]])
    rewrite_in_order(path, COLUMNS, 7, len(rows))


def test_a_row_cut_inside_its_last_number_is_flown_again(tmp_path):
    rows = [["0", "7", "ok", "", "1.0"], ["1", "7", "ok", "", "2.0"], ["2", "7", "ok", "", "1234.5678"]]
    path = tmp_path / "runs.csv"
    path.write_text(_text(rows)[:-4])  # hard kill: '...,1234.5' without its newline
    scan = scan_runs(path, COLUMNS, 7, 3)
    assert scan.done.tolist() == [True, True, False]
    _resume(path, rows, [2])
    assert path.read_text() == _text(rows)


def test_a_row_cut_inside_a_quoted_reason_does_not_swallow_the_rows_after_it(tmp_path):
    rows = [["0", "7", "ok", "", "1.0"], ["1", "7", "failed", "ValueError: a, b", "2.0"], ["2", "7", "ok", "", "3.0"]]
    full = _text(rows)
    path = tmp_path / "runs.csv"
    path.write_text(full[: full.index('"ValueError') + 5])
    assert scan_runs(path, COLUMNS, 7, 3).done.tolist() == [True, False, False]
    _resume(path, rows, [1, 2])
    assert path.read_text() == full


def test_the_end_offset_is_just_after_the_last_complete_row(tmp_path):
    rows = [["0", "7", "ok", "", "1.0"], ["1", "7", "ok", "", "2.0"]]
    full = _text(rows)
    path = tmp_path / "runs.csv"
    for cut, end in ((len(full), len(full)), (len(full) - 1, len(full) - len(csv_line(rows[1]))),
                     (len(csv_line(COLUMNS)) + 2, len(csv_line(COLUMNS)))):
        path.write_text(full[:cut])
        assert scan_runs(path, COLUMNS, 7, 2).end == end, cut


def test_a_quoted_field_cut_after_an_embedded_newline_is_not_complete(tmp_path):
    columns = ("index", "seed", "status", "reason")  # the reason last: the field count alone cannot tell
    path = tmp_path / "runs.csv"
    path.write_text(csv_line(columns) + csv_line(["0", "7", "ok", ""]) + '1,7,failed,"line one\n')
    assert [i for i, *_ in complete_rows(path, columns, 7, 2)] == [0]
