"""A handout as PDF, with fpdf2 (pure Python: no system libraries to install).

The HTML handout is written through fpdf2's HTML renderer with a Unicode font when the system
has DejaVu Sans (most Linux systems do), else with a core font and the text kept to Latin-1.
"""

from __future__ import annotations

import re
from pathlib import Path

from fpdf import FPDF

from game.engine.lessons.handout import Handout, handout_html

#: Where DejaVu Sans usually is; the first found is used.
FONT_PLACES = (Path("/usr/share/fonts/truetype/dejavu"), Path("/usr/share/fonts/dejavu"),
               Path("/Library/Fonts"), Path("C:/Windows/Fonts"))


def handout_pdf(handout: Handout, instructor: bool) -> bytes:
    pdf = FPDF(format="A4")
    pdf.set_margins(16, 16, 16)
    pdf.set_auto_page_break(True, margin=16)
    font = _unicode_font(pdf)
    pdf.add_page()
    body = handout_html(handout, instructor)
    body = re.sub(r"(?s)<head>.*?</head>", "", body)
    body = re.sub(r"</?(?:div|span)[^>]*>", "", body)  # layout only: fpdf2 draws none of it
    body = body.replace('<p class="why">', "<p>").replace('<p class="meta">', "<p>")
    if font is None:
        body = body.encode("latin-1", "replace").decode("latin-1")
    pdf.write_html(body, font_family=font or "helvetica")
    return bytes(pdf.output())


def _unicode_font(pdf: FPDF) -> str | None:
    for folder in FONT_PLACES:
        regular = folder / "DejaVuSans.ttf"
        if regular.is_file():
            pdf.add_font("dejavu", "", str(regular))
            for style, name in (("B", "DejaVuSans-Bold.ttf"), ("I", "DejaVuSans-Oblique.ttf"),
                                ("BI", "DejaVuSans-BoldOblique.ttf")):
                path = folder / name
                pdf.add_font("dejavu", style, str(path if path.is_file() else regular))
            mono = folder / "DejaVuSansMono.ttf"
            if mono.is_file():
                pdf.add_font("dejavumono", "", str(mono))
            return "dejavu"
    return None
