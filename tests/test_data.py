"""The shipped measurements load, in SI units, with the burn found where it is."""
import numpy as np
import pytest

from rocketbook.measurements.data import (LBF, PSI, SAMPLE_RATE, DATA_DIR, load_static_test,
                                          static_tests)


def test_six_tests_with_their_headers():
    tests = static_tests()
    assert [t.name for t in tests] == [f"LA8am_test{i}" for i in range(1, 7)]
    for t in tests:
        assert t.water_mass == pytest.approx(1.0)
        assert t.gauge_pressure == pytest.approx(40 * PSI)
        assert 273 < t.temperature < 320
        assert len(t.t) == len(t.thrust) > 10000
        assert t.t[1] == pytest.approx(1 / SAMPLE_RATE)


def test_units_are_newtons():
    path = DATA_DIR / "cu-static-thrust" / "LA8am_test2"
    first = [l for l in path.read_text().splitlines() if l.strip() and "%" not in l][0]
    summed_lbf = float(first.split("\t")[2])
    assert load_static_test(path).thrust[0] == pytest.approx(summed_lbf * LBF)


def test_burn_is_the_contiguous_run_around_the_peak():
    for t in static_tests():
        b = t.burn(2.0)
        s = t.smoothed()
        assert np.all(s[b] > 2.0)
        assert s[b.start - 1] <= 2.0 and s[b.stop] <= 2.0
        assert b.start <= int(np.argmax(s)) < b.stop
        duration = t.t[b][-1] - t.t[b][0]
        assert 0.15 < duration < 0.25          # README: "above 2 N for about 0.18-0.20 s"
        assert 10 < t.impulse() < 13            # README: "about 11-12 N·s"


# --- the multi-year static tests and the wind-tunnel runs --------------------------------
from rocketbook.measurements.data import (TUNNEL_REFERENCE_AREA, load_tunnel_run,  # noqa: E402
                             multiyear_static_tests, static_test_sources, wind_tunnel_runs)


def test_multiyear_tests_match_their_sources_row():
    tests = multiyear_static_tests()
    assert len(tests) == 27
    assert {t.year for t in tests} == {2016, 2017, 2018, 2020}
    sources = {r["copied_as"]: r for r in static_test_sources() if r["copied_as"]}
    assert len(static_test_sources()) == 105 and len(sources) == 27
    for t in tests:
        row = sources[f"raw/{t.name}.txt.gz"]
        assert int(row["year"]) == t.year
        assert len(t.t) == int(row["n_samples"])
        assert t.water_mass == pytest.approx(float(row["water_g_hdr"]) / 1000)
        assert t.gauge_pressure == pytest.approx(float(row["p_gauge_psi_hdr"]) * PSI)
        # the header's date and time, as sources.csv transcribes it
        assert t.date.replace(" ", "") == row["datetime"].replace(" ", "")


def test_an_unreadable_header_value_is_nan_not_an_error(tmp_path):
    path = DATA_DIR / "cu-static-thrust" / "LA8am_test2"
    text = path.read_text()
    broken = tmp_path / "broken"
    broken.write_text(text.replace("% Temperature:\t", "% Temperature:\t8.898.8.", 1))
    t = load_static_test(broken)
    assert np.isnan(t.temperature)
    assert t.water_mass == pytest.approx(1.0)


def test_gzipped_and_plain_files_read_the_same(tmp_path):
    import gzip
    path = DATA_DIR / "cu-static-thrust" / "LA8am_test2"
    gz = tmp_path / "LA8am_test2.txt.gz"
    gz.write_bytes(gzip.compress(path.read_bytes()))
    a, b = load_static_test(path), load_static_test(gz)
    assert a.name == b.name == "LA8am_test2"
    assert np.array_equal(a.thrust, b.thrust)


def test_tunnel_runs_in_si_units_by_step():
    runs = wind_tunnel_runs()
    assert len(runs) == 7
    first_line = (DATA_DIR / "cu-windtunnel-drag" / "raw" /
                  "2016_Group14_test1.txt").read_text().splitlines()[1].split(",")
    g14 = [r for r in runs if r.name == "2016_Group14_test1"][0]
    assert g14.airspeed[0] == float(first_line[3])
    assert g14.dynamic_pressure[0] == float(first_line[4])
    assert g14.axial_force[0] == float(first_line[24])
    for r in runs:
        means = r.step_means()
        assert len(means["airspeed"]) == len(r.airspeed) // 20
        # the Pitot pressure is ½ρV² of the tunnel's own density (to 1 %, above 4 m/s)
        fast = means["airspeed"] > 4
        q = 0.5 * means["density"][fast] * means["airspeed"][fast] ** 2
        assert np.allclose(means["dynamic_pressure"][fast], q, rtol=0.01)
    assert TUNNEL_REFERENCE_AREA == pytest.approx(0.008659, rel=1e-4)


def test_tunnel_file_of_another_format_is_refused(tmp_path):
    bad = tmp_path / "x.csv"
    bad.write_text("%a,b,c\n1,2,3\n")
    with pytest.raises(ValueError, match="28-column"):
        load_tunnel_run(bad)
