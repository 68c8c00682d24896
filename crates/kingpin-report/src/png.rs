//! SVG to PNG through resvg (tiny-skia), with the bundled TTF as the only font: the same
//! picture on every machine, no system fonts.

/// The bundled font as TrueType, for rasterising text.
#[cfg(feature = "png")]
const FONT_TTF: &[u8] = include_bytes!("../assets/KingpinSans.ttf");

/// Render an SVG document to PNG bytes at `scale`.
#[cfg(feature = "png")]
pub fn render(svg: &str, scale: f32) -> Result<Vec<u8>, String> {
    use resvg::{tiny_skia, usvg};
    if !(scale.is_finite() && scale > 0.0 && scale <= 8.0) {
        return Err(format!("PNG scale {scale} is not in (0, 8]"));
    }
    let mut opt = usvg::Options::default();
    opt.fontdb_mut().load_font_data(FONT_TTF.to_vec());
    opt.font_family = "Kingpin Sans".into();
    let tree = usvg::Tree::from_str(svg, &opt).map_err(|e| format!("SVG: {e}"))?;
    let size = tree.size();
    let (w, h) = ((size.width() * scale).ceil() as u32, (size.height() * scale).ceil() as u32);
    let mut pixmap = tiny_skia::Pixmap::new(w, h).ok_or_else(|| format!("cannot allocate a {w} x {h} image"))?;
    resvg::render(&tree, tiny_skia::Transform::from_scale(scale, scale), &mut pixmap.as_mut());
    pixmap.encode_png().map_err(|e| format!("PNG: {e}"))
}

/// Without the `png` feature: an error saying so.
#[cfg(not(feature = "png"))]
pub fn render(_svg: &str, _scale: f32) -> Result<Vec<u8>, String> {
    Err("PNG output is not built in (kingpin-report without the `png` feature)".into())
}

#[cfg(all(test, feature = "png"))]
mod tests {
    use crate::chart::{Chart, Series};

    /// A chart rendered: a PNG of twice the SVG size, not blank, with the text drawn (the font
    /// loads: the title row has dark pixels).
    #[test]
    fn charts_render_to_png_with_the_bundled_font() {
        let c = Chart::new("Lateral force", "alpha [deg]", "Fy [N]").with(Series::line(
            "Fz 1000 N",
            vec![-10.0, 0.0, 10.0],
            vec![1500.0, 0.0, -1500.0],
        ));
        let png = c.to_png(2.0).expect("png");
        assert!(png.starts_with(b"\x89PNG\r\n\x1a\n"));
        // IHDR: width and height big-endian at bytes 16..24
        let w = u32::from_be_bytes([png[16], png[17], png[18], png[19]]);
        let h = u32::from_be_bytes([png[20], png[21], png[22], png[23]]);
        assert_eq!((w, h), (1440, 840));
        let without_text = Chart::new("", "", "").with(Series::line("", vec![-10.0, 0.0, 10.0], vec![1500.0, 0.0, -1500.0]));
        // text makes the image compress worse: a clearly larger file
        assert!(png.len() > without_text.to_png(2.0).expect("png").len() + 2000);
        assert!(c.to_png(0.0).is_err());
    }
}
