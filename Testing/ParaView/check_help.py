"""The plugin's help: every property of SLICRenderView and of the SLIC settings documented, and
their pages in the plugin.

    python3 check_help.py --xml Plugin/ParaView/SLICRenderView.xml --qch SLIC.qch --plugin SLIC.so

What is tested:
- every property of SLICRenderView and of the settings proxy SLIC in the XML has a Documentation
  element with text (the GUI's tooltips, and the help pages, come from it);
- the compressed help (the .qch the build makes from that XML, a SQLite database) holds the pages
  views.SLICRenderView.html and settings.SLIC.html, each naming every property of its proxy (by
  its label where it has one, as the page does) and carrying its documentation;
- SLIC.so embeds that .qch (the GUI registers it under Help when it loads the plugin).
"""
import argparse
import base64
import re
import sqlite3
import sys
import xml.etree.ElementTree as ElementTree
import zlib

PAGES = {"views.SLICRenderView.html": "ProxyGroup[@name='views']/SLICRenderViewProxy",
         "settings.SLIC.html": "ProxyGroup[@name='settings']/SettingsProxy[@name='SLIC']"}
PROPERTIES = ("IntVectorProperty", "DoubleVectorProperty", "IdTypeVectorProperty", "StringVectorProperty")


def words(text):
    return " ".join(text.split())


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--xml", required=True)
    parser.add_argument("--qch", required=True)
    parser.add_argument("--plugin", required=True)
    args = parser.parse_args()
    failures = []

    def expect(ok, message):
        print(("ok: " if ok else "FAILED: ") + message, flush=True)
        if not ok:
            failures.append(message)

    root = ElementTree.parse(args.xml).getroot()
    database = sqlite3.connect(args.qch)
    for page_name, path in PAGES.items():
        proxy = root.find(path)
        # The page heads each property with its label where it has one, as the GUI shows it.
        properties = {p.get("label") or p.get("name"): words(p.findtext("Documentation") or "") for tag in PROPERTIES
                      for p in proxy.iter(tag)}
        expect(len(properties) >= 7, f"{len(properties)} properties in {path}")
        undocumented = sorted(name for name, text in properties.items() if not text)
        expect(not undocumented, f"{path}: every property documented (undocumented: {undocumented})")
        row = database.execute("SELECT d.Data FROM FileNameTable n JOIN FileDataTable d ON n.FileId = d.Id "
                               "WHERE n.Name = ?", (page_name,)).fetchone()
        expect(row is not None and row[0] is not None, f"{args.qch} holds {page_name}")
        if row is not None and row[0] is not None:
            page = words(re.sub(r"<[^>]+>", " ", zlib.decompress(row[0][4:]).decode()))  # qCompress: 4 bytes of size
            missing = sorted(name for name, text in properties.items() if name not in page or text not in page)
            expect(not missing, f"{page_name} names and documents every property (missing: {missing})")
    with open(args.qch, "rb") as qch, open(args.plugin, "rb") as plugin:
        start = base64.b64encode(qch.read(48)).decode()
        expect(start.encode() in plugin.read(), f"{args.plugin} embeds {args.qch}")
    print("help: " + ("all checks passed" if not failures else f"{len(failures)} failure(s)"), flush=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
