"""Checks the plugin's server-manager XML (Plugin/*.xml) for what a ParaView user relies on:
  - every filter proxy is in the one menu category "Anisotropic Quad Meshing";
  - every property (except the input) has a non-empty <Documentation> (the panel's help);
  - every property of a filter appears in exactly one <PropertyGroup>;
  - every array property has an ArrayListDomain tied to an InputArrayDomain (of its proxy's
    input, or of the input of the proxy it inherits from) that filters by the number of components (tensors 6 or 9, vectors 3, scalars 1), but for lists of arrays
    (repeat_command, such as the Hessian's solution arrays, whose every component is a field);
  - every proxy has a short and a long help.
Usage: python3 TestPluginXML.py PLUGIN_DIR. Exit 1 with one FAIL line per problem.
"""
import glob
import os
import sys
import xml.etree.ElementTree as ET

CATEGORY = "Anisotropic Quad Meshing"
PROPERTY_TAGS = ("IntVectorProperty", "DoubleVectorProperty", "StringVectorProperty",
                 "IdTypeVectorProperty", "ProxyProperty", "InputProperty")
EXPECTED_COMPONENTS = {"Tensors": {"6,9", "9,6"}, "Vectors": {"3"}, "Scalars": {"1"}}

failures = []


def fail(message):
    print("FAIL: " + message)
    failures.append(message)


def documentation(element):
    doc = element.find("Documentation")
    return "" if doc is None else " ".join((doc.text or "").split())


def check_proxy(path, group, proxy, bases):
    name = proxy.get("name")
    where = "%s: %s" % (os.path.basename(path), name)
    doc = proxy.find("Documentation")
    if doc is None or not doc.get("short_help") or not doc.get("long_help"):
        fail(where + ": no short_help/long_help")
    menu = proxy.find("Hints/ShowInMenu")
    if group == "filters" and (menu is None or menu.get("category") != CATEGORY):
        fail(where + ": not in the menu category '%s'" % CATEGORY)
    # The input's array domains, its own and those of the proxy it inherits from (the mesher's
    # input is RectanglePacking's).
    inputs = {}
    base = proxy
    while base is not None:
        for d in base.iter("InputArrayDomain"):
            inputs.setdefault(d.get("name"), d)
        base = bases.get(base.get("base_proxyname"))
    grouped = [p.get("name") for g in proxy.findall("PropertyGroup") for p in g.findall("Property")]
    checked = 0
    for prop in proxy:
        if prop.tag not in PROPERTY_TAGS:
            continue
        checked += 1
        pname = prop.get("name")
        if prop.tag != "InputProperty":
            if len(documentation(prop)) < 20:
                fail("%s.%s: no documentation" % (where, pname))
            if group == "filters" and grouped.count(pname) != 1:
                fail("%s.%s: in %d property groups (want 1)" % (where, pname, grouped.count(pname)))
        for domain in prop.findall("ArrayListDomain"):
            kind = domain.get("attribute_type")
            linked = inputs.get(domain.get("input_domain_name"))
            if linked is None:
                fail("%s.%s: array list not filtered by an InputArrayDomain" % (where, pname))
            elif kind in EXPECTED_COMPONENTS and prop.get("repeat_command") != "1" and \
                    linked.get("number_of_components") not in EXPECTED_COMPONENTS[kind]:
                fail("%s.%s: %s listed with %s components" % (
                    where, pname, kind, linked.get("number_of_components")))
    print("ok:   %s: %d properties checked" % (where, checked))
    return checked


def main(argv):
    if len(argv) != 1:
        print(__doc__)
        return 2
    files = sorted(glob.glob(os.path.join(argv[0], "*.xml")))
    bases = {}
    for path in files:
        for group in ET.parse(path).getroot().findall("ProxyGroup"):
            for proxy in group:
                bases[proxy.get("name")] = proxy
    proxies = 0
    for path in files:
        root = ET.parse(path).getroot()
        for group in root.findall("ProxyGroup"):
            for proxy in group:
                if proxy.tag.endswith("Proxy"):
                    proxies += 1
                    check_proxy(path, group.get("name"), proxy, bases)
    if proxies < 4:
        fail("only %d proxies found in %s" % (proxies, argv[0]))
    if failures:
        print("%d problem(s)" % len(failures))
        return 1
    print("TestPluginXML: %d proxies in %d files, all checks passed" % (proxies, len(files)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
