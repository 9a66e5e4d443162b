import pytest

from mocomp import plot


def test_read_csv_names_the_file_of_a_malformed_table(tmp_path):
    f = tmp_path / "x.csv"
    f.write_text("a,b\n1,2\n3,oops\n")
    with pytest.raises(ValueError, match="x.csv"):
        plot.read_csv(f)
    f.write_text("")
    with pytest.raises(ValueError, match="empty"):
        plot.read_csv(f)


def test_plot_command_fails_cleanly_on_a_missing_run(tmp_path, capsys):
    assert plot.main(["task-space", str(tmp_path / "missing")]) == 2
    assert "mocomp.plot" in capsys.readouterr().err
