"""The shop drawings' pages as PDF and SVG files, through TechDrawGui (FreeCAD's GUI must be up:
under Xvfb where there is no display)."""

import os
import shutil
import subprocess

from ..compute.workshop import page_files, refuse_overwrite


def export_pages(pages, folder, stem="sheets", overwrite=False):
    """PDF (all pages in one file when pdfunite is there, one file a page otherwise) and one SVG
    per page, through TechDrawGui (FreeCAD's GUI must be up: under Xvfb without a display).
    Existing files are refused unless ``overwrite``. Returns the files written."""
    import FreeCADGui as Gui
    import TechDrawGui

    refuse_overwrite(page_files(len(pages), folder, stem), overwrite)
    os.makedirs(folder, exist_ok=True)
    pdfs, out = [], []
    for i, page in enumerate(pages):
        # a page of a document just opened has no page view until it is shown, and its views
        # draw nothing until they recompute with it shown: show, recompute, export, page by page
        vp = getattr(page, "ViewObject", None)
        if vp is not None:
            vp.Visibility = True
            try:
                vp.show()
                vp.doubleClicked()
            except Exception:
                pass
        for _ in range(3):
            Gui.updateGui()
        for v in page.Views:
            if getattr(v, "ViewObject", None) is not None:
                v.ViewObject.Visibility = True  # a hidden view prints nothing
            v.touch()
        page.Document.recompute()
        for _ in range(3):
            Gui.updateGui()
        pdf = os.path.join(folder, "%s_%d.pdf" % (stem, i + 1))
        svg = os.path.join(folder, "%s_%d.svg" % (stem, i + 1))
        TechDrawGui.exportPageAsPdf(page, pdf)
        TechDrawGui.exportPageAsSvg(page, svg)
        pdfs.append(pdf)
        out.append(svg)
    merged = os.path.join(folder, stem + ".pdf")
    if shutil.which("pdfunite") and len(pdfs) > 1:
        subprocess.run(["pdfunite"] + pdfs + [merged], check=True)
        for p in pdfs:
            os.remove(p)
        out.append(merged)
    elif len(pdfs) == 1:
        os.replace(pdfs[0], merged)
        out.append(merged)
    else:
        out += pdfs
    return out
