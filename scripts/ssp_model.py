"""Reading SSP scenarios and FMU model descriptions with ElementTree, as plain data.

Shared by the FMPy-driven masters that check and benchmark cosim-master
(tests/python/test_master.py, scripts/bench_paper.py). Read directly rather than through FMPy
so that an absent `dependencies` attribute (depends on everything) is told from an empty one.
"""
import pathlib
import xml.etree.ElementTree as ET
import zipfile


def local(tag):
    return tag.rsplit("}", 1)[-1]


def children(el, name):
    return [c for c in el if local(c.tag) == name]


def child(el, name):
    found = children(el, name)
    return found[0] if found else None


# ---------------------------------------------------------------- model descriptions

class Model:
    """What the reference needs from modelDescription.xml (read with ElementTree, not FMPy, so
    that an absent `dependencies` attribute can be told from an empty one)."""

    def __init__(self, fmu_file):
        with zipfile.ZipFile(fmu_file) as z:
            root = ET.fromstring(z.read("modelDescription.xml"))
        self.guid = root.get("guid")
        cs = child(root, "CoSimulation")
        self.identifier = cs.get("modelIdentifier")
        de = child(root, "DefaultExperiment")
        self.default = {k: float(de.get(k)) for k in ("startTime", "stopTime", "stepSize")
                        if de is not None and de.get(k) is not None}
        self.vars = []
        for sv in children(child(root, "ModelVariables"), "ScalarVariable"):
            ty = next(local(c.tag) for c in sv if local(c.tag) in
                      ("Real", "Integer", "Boolean", "String", "Enumeration"))
            self.vars.append(dict(name=sv.get("name"), vr=int(sv.get("valueReference")),
                                  causality=sv.get("causality", "local"),
                                  type="Integer" if ty == "Enumeration" else ty))
        self.index = {v["name"]: i for i, v in enumerate(self.vars)}
        ms = child(root, "ModelStructure")

        def unknowns(name):
            out = {}
            lst = child(ms, name) if ms is not None else None
            for u in children(lst, "Unknown") if lst is not None else []:
                d = u.get("dependencies")
                out[int(u.get("index")) - 1] = None if d is None else [int(x) - 1 for x in d.split()]
            return out

        self.outputs = unknowns("Outputs")
        self.initial = unknowns("InitialUnknowns")

    def deps(self, i, phase):
        def all_knowns(with_params):
            return [j for j, v in enumerate(self.vars)
                    if v["causality"] == "input" or (with_params and v["causality"] == "parameter")]
        if phase == "init" and i in self.initial:
            d = self.initial[i]
            return all_knowns(True) if d is None else d
        if i in self.outputs:
            d = self.outputs[i]
            return all_knowns(False) if d is None else d
        return []


# ---------------------------------------------------------------- scenario reading

def parse_value(el):
    kind, text = local(el.tag), el.get("value")
    if kind == "Real":
        return float(text)
    if kind in ("Integer", "Enumeration"):
        return int(text)
    if kind == "Boolean":
        return text in ("true", "1")
    return text


def parameter_set(el):
    params = child(el, "Parameters")
    return [(p.get("name"), parse_value(list(p)[0])) for p in children(params, "Parameter")] \
        if params is not None else []


def bindings(owner, base):
    out = []
    pbs = child(owner, "ParameterBindings")
    for pb in children(pbs, "ParameterBinding") if pbs is not None else []:
        prefix = pb.get("prefix", "")
        if pb.get("source"):
            values = parameter_set(ET.parse(base / pb.get("source")).getroot())
        else:
            values = parameter_set(child(child(pb, "ParameterValues"), "ParameterSet"))
        out += [(prefix + n, v) for n, v in values]
    return out


class Scenario:
    def __init__(self, path, workdir):
        path = pathlib.Path(path)
        if path.suffix == ".fmu":
            name = path.stem
            self.components = [(name, path)]
            self.connections = []
            self.params = []
            m = Model(path)
            self.start = m.default.get("startTime", 0.0)
            self.stop = m.default["stopTime"]
            self.step = m.default["stepSize"]
            self.single = True
            return
        self.single = False
        with zipfile.ZipFile(path) as z:
            z.extractall(workdir)
        base = pathlib.Path(workdir)
        root = ET.parse(base / "SystemStructure.ssd").getroot()
        system = child(root, "System")
        self.components, self.params, self.connections = [], [], []
        for c in children(child(system, "Elements"), "Component"):
            self.components.append((c.get("name"), base / c.get("source")))
            self.params += [(c.get("name"), n, v) for n, v in bindings(c, base)]
        names = sorted((c for c, _ in self.components), key=len, reverse=True)
        for n, v in bindings(system, base):
            comp = next(c for c in names if n.startswith(c + "."))
            self.params.append((comp, n[len(comp) + 1:], v))
        for c in children(child(system, "Connections"), "Connection"):
            lt = child(c, "LinearTransformation")
            t = None if lt is None else (float(lt.get("factor", 1)), float(lt.get("offset", 0)))
            self.connections.append(((c.get("startElement"), c.get("startConnector")),
                                     (c.get("endElement"), c.get("endConnector")), t))
        de = child(root, "DefaultExperiment")
        self.start = float(de.get("startTime", 0))
        self.stop = float(de.get("stopTime"))
        self.step = float(next(e for e in de.iter() if local(e.tag) == "FixedStepAlgorithm")
                          .get("baseStepSize"))
