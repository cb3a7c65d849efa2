"""The paper's parameters and every number it reports: one source for the book and the tests.

T. Sasagawa (笹川民雄), 「断熱膨張の物理」 ("The physics of adiabatic expansion"), Niigata
Prefectural Sanjō High School, 1994-95; programs 資料1 WROCKET.BAS (1994-07-07) and 資料2
GROCKET.BAS (1994-11-01).  The paper takes 1 atm = 1.0e5 Pa; so does everything here.

Each :class:`Reading` carries the value as printed, the half-width of its last printed digit
(``rounding``: "agrees within the paper's rounding" means ``|book - value| <= rounding``), and
where it comes from, quoted.  Nothing here is tuned: these are the paper's numbers, as printed.

A reading's ``kind`` is ``"prediction"`` (the model computes it) or ``"input"`` (an input of
the paper's case echoed back: the starting temperature is T0, the starting mass is the bottle
plus the water put in, K = W at the start holds because the paper chose P0 = 2 P_A).  Inputs
agree by construction, so counts of agreement ("n of N") count predictions only.
"""
from __future__ import annotations

from dataclasses import dataclass

ATM = 1.0e5
"""The paper's atmosphere [Pa] ("2.0atm (2.0×10⁵N/m²)")."""

DT = 0.0002
"""The programs' Runge-Kutta step [s] (both listings, line 310 / 360)."""

WATER = dict(p0=2.0e5, fill=0.2, p_atm=1.0e5, bottle_area=0.0064, length=0.25,
             nozzle_area=0.00031 / 2, dry_mass=0.06, T0=300.0, gamma=1.4, rho=1000.0, g=9.8)
"""資料1 lines 170-260: S = .00031/2 (effective = half the real nozzle area), S1 = .0064,
P0 = 200000, PA = 100000, M0 = .06, L = .25, X0 = .2 (so 1/5 of the bottle is water),
H = 1.4, ROW = 1000, T0 = 300; g = 9.8 in FNB."""

GAS = dict(p0=3.0e5, p_atm=1.0e5, volume=0.0064 * 0.25, nozzle_area=0.00031 / 2, dry_mass=0.06,
           T0=300.0, gamma=1.4, molar_mass=0.029, R=8.31, g=9.8)
"""資料2 lines 170-260: S = .00031/2, V0 = .0064*.25, H = 1.4, M0 = .06, PA = 100000,
P0 = 300000, T0 = 300, MA = 29*.001, CV = 8.31*5/2 (so C_V = R/(γ-1) at γ = 1.4)."""

BOTTLE = dict(radius=0.045, length=0.25, dry_mass=0.06, nozzle_radius=0.010)
"""§3: "半径4.5cm, 長さ25cm, 質量60gの円柱 ... 噴出口の半径1.0cm"; the programs round
π·0.045² to .0064 m² and π·0.010² to .00031 m²."""


@dataclass(frozen=True)
class Reading:
    """A number the paper reports."""

    key: str
    value: float
    unit: str
    rounding: float
    source: str
    quote: str = ""
    kind: str = "prediction"

    def agrees(self, book_value: float) -> bool:
        """True when ``book_value`` rounds to the paper's printed value."""
        return abs(book_value - self.value) <= self.rounding * (1 + 1e-9)


def _r(key, value, unit, rounding, source, quote="", kind="prediction"):
    if kind not in ("prediction", "input"):
        raise ValueError(f"kind must be 'prediction' or 'input', not {kind!r}")
    return key, Reading(key, value, unit, rounding, source, quote, kind)


WATER_READINGS = dict([
    _r("burn_time", 0.18, "s", 0.005, "§3, Figs 3-6", "約0.18秒という非常に短い時間に噴出は完了する"),
    _r("exhaust_velocity_start", 14, "m/s", 0.5, "§3, Fig. 3", "噴出速度が14m/sから10m/sに下がる"),
    _r("exhaust_velocity_end", 10, "m/s", 0.5, "§3, Fig. 3", "噴出速度が14m/sから10m/sに下がる"),
    _r("thrust_start", 31, "N", 0.5, "§3, Fig. 3", "推進力は31Nから15Nに減少する"),
    _r("thrust_end", 15, "N", 0.5, "§3, Fig. 3", "推進力は31Nから15Nに減少する"),
    _r("mass_start", 0.380, "kg", 0.0005, "§3, Fig. 4", "ロケットの質量が...380gから63gに激減する",
       kind="input"),
    _r("mass_end", 0.063, "kg", 0.0005, "§3, Fig. 4", "ロケットの質量が...380gから63gに激減する"),
    _r("acceleration_start", 72, "m/s²", 0.5, "§3, Fig. 4", "加速度は逆に72m/s²から222m/s²に増加する"),
    _r("acceleration_end", 222, "m/s²", 0.5, "§3, Fig. 4", "加速度は逆に72m/s²から222m/s²に増加する"),
    _r("pressure_end", 1.4e5, "Pa", 0.05e5, "§3, Fig. 5", "圧力が1.4atmまで下がる"),
    _r("temperature_start", 300.0, "K", 0.5, "§3, Fig. 5",
       "温度は27℃から3℃まで急激に降下する (27 °C = 300 K)", kind="input"),
    _r("temperature_end", 276.0, "K", 0.5, "§3, Fig. 5", "温度は27℃から3℃まで急激に降下する (3 °C = 276 K)"),
    _r("kinetic_to_work_start", 1.0, "", 0.05, "§3, Fig. 6",
       "最初は噴出する水の運動エネルギーと,水が大気を押しのける仕事は等しく", kind="input"),
    _r("burnout_height", 1.2, "m", 0.05, "§3, Fig. 7", "噴射終了時に高さ1.2mの地点で最高速度17m/sに達し"),
    _r("burnout_velocity", 17, "m/s", 0.5, "§3, Fig. 7", "噴射終了時に高さ1.2mの地点で最高速度17m/sに達し"),
    _r("apex_time", 1.9, "s", 0.05, "§3, Fig. 7", "時刻1.9秒で最高点に達し,17mまで上がる"),
    _r("apex_height", 17, "m", 0.5, "§3, Fig. 7", "時刻1.9秒で最高点に達し,17mまで上がる"),
    _r("best_fill_2atm", 0.20, "", 0.05, "§3, Fig. 8 (read off a graph: 'about')",
       "水の体積が容器の約20%のときに最高点の高さが最大となった"),
    _r("best_fill_3atm", 0.30, "", 0.05, "§3, Fig. 8 (read off a graph: 'about')",
       "3.0atm, 4.0atmと大きくなるにしたがって、この水の割合も30%くらいに大きくなる"),
    _r("best_fill_4atm", 0.30, "", 0.05, "§3, Fig. 8 (read off a graph: 'about')",
       "3.0atm, 4.0atmと大きくなるにしたがって、この水の割合も30%くらいに大きくなる"),
])
"""§3 (water rocket, 2.0 atm, water 1/5): every number the text reads off Figs 3-8."""

GAS_READINGS = dict([
    _r("choking_threshold", 1.89e5, "Pa", 0.005e5, "§6", "容器内の気体の圧力Pが1.89atmよりも大きい場合"),
    _r("critical_temperature_ratio", 0.833, "", 0.0005, "§6", "T* = 2T/(γ+1) = 0.833T"),
    _r("critical_pressure_ratio", 0.528, "", 0.0005, "§6", "P* = P(2/(γ+1))^(γ/(γ-1)) = 0.528P"),
    _r("critical_density_ratio", 0.634, "", 0.0005, "§6", "ρ* = ρ(2/(γ+1))^(1/(γ-1)) = 0.634ρ"),
    _r("burn_time", 0.054, "s", 0.0005, "§6, Fig. 11", "噴出に要する時間が0.054秒と極めて短い"),
    _r("exhaust_velocity_choked", 300, "m/s", 50, "§6, Fig. 11 ('about', one significant figure)",
       "噴射速度は,噴出口の局所音速と等しく,約300m/sで"),
    _r("thrust_start", 34, "N", 0.5, "§6, Fig. 11", "推進力F=ρ'Sv²の大きさは,初めの値は34Nであり"),
    _r("acceleration_start", 515, "m/s²", 0.5, "§6, Fig. 12", "初期の加速度は515m/s²で"),
    _r("acceleration_ratio_to_water", 7, "", 0.5, "§6, Fig. 12", "水ロケットの約7倍である"),
    _r("temperature_start", 300.0, "K", 0.5, "§6, Fig. 13", "温度が300[K](27℃)から223[K](-50℃)まで",
       kind="input"),
    _r("temperature_end", 223.0, "K", 0.5, "§6, Fig. 13", "温度が300[K](27℃)から223[K](-50℃)まで"),
    _r("internal_to_work_start", 4, "", 0.5, "§6, Fig. 14",
       "噴出気体が運び去る内部エネルギーUが...仕事Wおよび...運動エネルギーKに...よりも約4倍大きい"),
    _r("exit_temperature_start", 250.0, "K", 0.5, "§6, Fig. 15", "噴出気体の温度は,最初にすでに250[K](-23℃)であり"),
    _r("choked_until", 0.018, "s", 0.0005, "§6, Fig. 15", "臨界圧力P*が1atmになるまでは(t<0.018秒の間)"),
    _r("burnout_height", 0.45, "m", 0.005, "§6, Fig. 16", "高さ0.45mという低い地点で噴出は終了し"),
    _r("burnout_velocity", 12, "m/s", 0.5, "§6, Fig. 16", "そのときのロケットの速度は12m/sである"),
    _r("apex_height", 7.7, "m", 0.05, "§6, Figs 16-17", "最高点の高さは7.7mであった"),
    _r("apex_height_6atm", 61, "m", 0.5, "§6, Fig. 17", "6.0atmでは61mまで上がる"),
])
"""§6 (gas rocket, 3.0 atm): the critical ratios and every number read off Figs 11-17."""
