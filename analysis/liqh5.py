"""The one reader of liq's HDF5 files for analysis/: the layout the README documents
("Replica file (HDF5)", "Study file (HDF5)", the loop file of "The loop"), read through h5py
and nothing else.

A study file gives its conditions, its replica table, its summary (conditions, curves with
their band, effects) and every distinct replica's file under /replicas/<id>; a replica file
is one replica. Both come back as plain numpy arrays and dicts, so the figures never touch
h5py themselves.
"""
import h5py
import numpy as np


def _text(v):
    if isinstance(v, bytes):
        return v.decode()
    if isinstance(v, np.ndarray) and v.dtype.kind in "OS":
        return [_text(x) for x in v]
    return v


def _columns(group):
    """Every dataset of a group as {name: array or list of str}; subgroups left out."""
    out = {}
    for name, d in group.items():
        if isinstance(d, h5py.Dataset):
            out[name] = _text(d[()])
    return out


def _attrs(obj):
    return {k: _text(v) for k, v in obj.attrs.items()}


class Replica:
    """One replica's file, at a path or as a group of a study file (/replicas/<id>)."""

    def __init__(self, group, rid=""):
        self.id = rid
        self.result = _attrs(group["result"])
        self.units = _attrs(group["result/units"]) if "units" in group["result"] else {}
        self.series = {k: np.asarray(v[()]) for k, v in group["series"].items()} if "series" in group else {}
        self.extrema = {k: np.asarray(v[()]) for k, v in group["extrema"].items()} if "extrema" in group else {}
        self.series_units = {k: _text(v.attrs.get("unit", "")) for k, v in group["series"].items()} if "series" in group else {}
        self.resolved = _text(group["resolved"][()]) if "resolved" in group else ""

    @property
    def status(self):
        return self.result.get("status", "")

    def number(self, name, default=float("nan")):
        v = self.result.get(name, default)
        try:
            return float(v)
        except (TypeError, ValueError):
            return default


class Study:
    """A study file: conditions, replica table, summary and the replicas' own files."""

    def __init__(self, path):
        self.path = path
        with h5py.File(path, "r") as f:
            if "study" not in f:
                raise ValueError(f"{path}: not a liq study file (no /study)")
            self.attrs = _attrs(f)  # name, seed, base, liq_version, replica_store
            self.study_yaml = _text(f["study"][()])
            self.run = _attrs(f["run"]) if "run" in f else {}
            self.conditions = _columns(f["conditions"])
            self.condition_values = _columns(f["conditions/values"]) if "values" in f["conditions"] else {}
            self.table = _columns(f["replica_table"])
            s = f["summary"]
            self.summary = _columns(s["conditions"])
            self.curves = _columns(s["curves"])
            self.band = _columns(s["curves/band"]) if "band" in s["curves"] else {}
            self.effects = _columns(s["effects"])
            self.replicas = {rid: Replica(g, rid) for rid, g in f["replicas"].items()}
            # nan_reason attributes, for a figure or table that must say why a value is missing
            self.nan_reasons = {}
            for part in ("conditions", "curves", "effects"):
                for name, d in s[part].items():
                    if isinstance(d, h5py.Dataset) and "nan_reason" in d.attrs:
                        self.nan_reasons[f"/summary/{part}/{name}"] = _text(d.attrs["nan_reason"])
            self.units = {}
            for part in ("conditions", "curves", "effects"):
                for name, d in s[part].items():
                    if isinstance(d, h5py.Dataset) and "unit" in d.attrs:
                        self.units[f"/summary/{part}/{name}"] = _text(d.attrs["unit"])

    @property
    def n_conditions(self):
        return len(self.conditions["index"])

    def replicas_of(self, condition):
        """(table row, Replica or None) of a condition's replicas, in canonical order."""
        out = []
        for i, c in enumerate(self.table["condition"]):
            if int(c) == condition:
                out.append((i, self.replicas.get(self.table["id"][i])))
        return out

    def row(self, name, i):
        """Row i of a replica-table column."""
        return self.table[name][i]


class Loop:
    """A loop file (liq loop -o FILE.h5): the verdict, per condition measured, model before and
    after, the residual tests, the candidates' scores and signatures, the null draws."""

    def __init__(self, path):
        self.path = path
        with h5py.File(path, "r") as f:
            if _text(f.attrs.get("kind", "")) != "loop":
                raise ValueError(f"{path}: not a liq loop file (attribute kind is not 'loop')")
            self.attrs = _attrs(f)
            self.conditions = _columns(f["conditions"])
            self.diagnosis = _columns(f["diagnosis"])
            self.candidates = _columns(f["candidates"])
            self.discrepancy = dict(_columns(f["discrepancy"]), **_attrs(f["discrepancy"]))
            self.sensitivity = _attrs(f["sensitivity"]) if "sensitivity" in f else {}
            self.null_draws = _attrs(f["null_draws"]) if "null_draws" in f else {}
            self.signatures = {}
            for name, g in f["signatures"].items():
                self.signatures[name] = dict(_columns(g), **_attrs(g))
            self.covariance = np.asarray(f["covariance"][()])
        self.nan_reasons = {"/conditions/model_after": "no estimate after (see why)",
                            "/conditions/model_before": "no model estimate (see why)"}

    @property
    def used(self):
        """Indices of the conditions that entered the comparison."""
        return [i for i, u in enumerate(self.conditions["used"]) if u]


def kind(path):
    """'study', 'replica', 'loop' or '' for another file."""
    with h5py.File(path, "r") as f:
        if _text(f.attrs.get("kind", "")) == "loop":
            return "loop"
        if "study" in f:
            return "study"
        if "result" in f:
            return "replica"
    return ""


def open_replica(path):
    with h5py.File(path, "r") as f:
        return Replica(f, path)
