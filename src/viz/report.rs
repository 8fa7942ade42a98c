//! A tiny assembler for self-contained HTML reports: headings, prose,
//! tables, inline SVG figures and animation players, in one file.

use std::fmt::Write as _;
use std::path::Path;

use super::error::VizError;
use super::html::{PLAYER_CSS, STATUS_ELEMENTS, SUPPORT_HEAD_SCRIPT, player_markup, player_script};
use super::io::{extension_of, write_atomic};
use super::scene::Animation;

/// One section of a report.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Section {
    /// Heading (plain text; escaped when rendered).
    pub heading: String,
    /// Body HTML, inserted verbatim: escape any text with [`html_escape`]
    /// and build tables with [`table_html`].
    pub html: String,
    /// Figures as `(caption, svg_document)`; the SVG is inlined, the caption escaped.
    pub images: Vec<(String, String)>,
    /// Optional animation player shown after the images. Any number of
    /// sections may have one: the first player on the page uses the plain
    /// control ids (`play`, `scrub`, `speed`, `readout`), player `k ≥ 2`
    /// uses `anim{k}-play` etc.
    pub animation: Option<Animation>,
}

impl Section {
    /// A section with a heading and body HTML.
    pub fn new(heading: impl Into<String>, html: impl Into<String>) -> Self {
        Section { heading: heading.into(), html: html.into(), ..Section::default() }
    }
    /// Adds an inline SVG figure with a caption.
    pub fn image(mut self, caption: impl Into<String>, svg: impl Into<String>) -> Self {
        self.images.push((caption.into(), svg.into()));
        self
    }
    /// Attaches an animation player.
    pub fn animation(mut self, anim: Animation) -> Self {
        self.animation = Some(anim);
        self
    }
}

/// A report: a title and sections.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Report {
    /// Page title and top heading.
    pub title: String,
    /// The sections, in order.
    pub sections: Vec<Section>,
}

impl Report {
    /// An empty report.
    pub fn new(title: impl Into<String>) -> Self {
        Report { title: title.into(), sections: Vec::new() }
    }
    /// Appends a section.
    pub fn section(mut self, s: Section) -> Self {
        self.sections.push(s);
        self
    }
    /// Renders the whole report as one HTML page.
    pub fn to_html(&self) -> String {
        to_html(self)
    }
    /// Saves the report (`.html`), atomically.
    pub fn save(&self, path: &Path) -> Result<(), VizError> {
        extension_of(path, &["html"])?;
        write_atomic(path, to_html(self).as_bytes())
    }
}

/// Escapes `&`, `<`, `>`, `"` and `'` for HTML text and attributes.
pub fn html_escape(s: &str) -> String {
    super::svgutil::xml_escape(s)
}

/// An HTML table; headers and cells are plain text and get escaped.
/// Cells that parse as numbers are right-aligned.
pub fn table_html(headers: &[&str], rows: &[Vec<String>]) -> String {
    let mut out = String::from("<table>\n<thead><tr>");
    for h in headers {
        let _ = write!(out, "<th>{}</th>", html_escape(h));
    }
    out.push_str("</tr></thead>\n<tbody>\n");
    for row in rows {
        out.push_str("<tr>");
        for cell in row {
            let numeric = cell.trim().parse::<f64>().is_ok();
            let _ =
                write!(out, "<td{}>{}</td>", if numeric { " class=\"num\"" } else { "" }, html_escape(cell));
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</tbody>\n</table>\n");
    out
}

/// Strips an XML declaration / doctype so the SVG can be inlined, and
/// makes its element ids unique on the page by appending `-{suffix}` to
/// every `id="…"` and to the matching `url(#…)` / `href="#…"` references
/// (every figure uses the same clip-path id on its own).
fn inline_svg(svg: &str, suffix: &str) -> String {
    let s = svg.trim_start();
    let mut s = match s.find("<svg") {
        Some(i) => s[i..].to_string(),
        None => s.to_string(),
    };
    let mut ids = Vec::new();
    let mut rest = s.as_str();
    while let Some(i) = rest.find(" id=\"") {
        rest = &rest[i + 5..];
        if let Some(j) = rest.find('"') {
            ids.push(rest[..j].to_string());
            rest = &rest[j..];
        }
    }
    ids.sort();
    ids.dedup();
    for id in ids {
        let new = format!("{id}-{suffix}");
        s = s
            .replace(&format!(" id=\"{id}\""), &format!(" id=\"{new}\""))
            .replace(&format!("url(#{id})"), &format!("url(#{new})"))
            .replace(&format!("href=\"#{id}\""), &format!("href=\"#{new}\""));
    }
    s
}

const REPORT_CSS: &str = "\
body{font-family:'DejaVu Sans',Verdana,Arial,sans-serif;max-width:1100px;margin:24px auto;padding:0 16px;color:#222;line-height:1.45}
h1{font-size:26px;border-bottom:2px solid #0072b2;padding-bottom:6px}
h2{font-size:20px;margin-top:32px;color:#114}
table{border-collapse:collapse;margin:10px 0;font-size:14px}
th,td{border:1px solid #ccc;padding:4px 10px;text-align:left}
th{background:#f2f4f8}
td.num{text-align:right;font-variant-numeric:tabular-nums}
figure{margin:14px 0;display:inline-block;max-width:100%}
figure svg{max-width:100%;height:auto;border:1px solid #eee}
figcaption{font-size:13px;color:#555;margin-top:4px}
";

/// Renders the report as one self-contained HTML page (inline CSS, inline
/// SVG, the player script at most once).
pub fn to_html(report: &Report) -> String {
    let title = html_escape(&report.title);
    let mut body = String::new();
    let mut players = 0usize;
    let mut figures = 0usize;
    for (i, s) in report.sections.iter().enumerate() {
        let _ = writeln!(body, "<section id=\"section-{}\">", i + 1);
        if !s.heading.is_empty() {
            let _ = writeln!(body, "<h2>{}</h2>", html_escape(&s.heading));
        }
        body.push_str(&s.html);
        body.push('\n');
        for (caption, svg) in &s.images {
            figures += 1;
            let _ = writeln!(
                body,
                "<figure>\n{}\n<figcaption>{}</figcaption>\n</figure>",
                inline_svg(svg, &format!("fig{figures}")).trim_end(),
                html_escape(caption)
            );
        }
        if let Some(anim) = &s.animation {
            players += 1;
            let prefix = if players == 1 { String::new() } else { format!("anim{players}-") };
            body.push_str("<div>\n");
            body.push_str(&player_markup(anim, &prefix));
            body.push_str("</div>\n");
        }
        body.push_str("</section>\n");
    }
    let panels = report.sections.iter().any(|s| s.animation.as_ref().is_some_and(|a| !a.panels.is_empty()));
    let script = player_script(panels);
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>{title}</title>\n{SUPPORT_HEAD_SCRIPT}<style>\n{REPORT_CSS}{PLAYER_CSS}</style>\n</head>\n<body>\n\
         <h1>{title}</h1>\n{body}{STATUS_ELEMENTS}{script}</body>\n</html>\n"
    )
}

#[cfg(test)]
mod tests {
    use super::super::scene::{Animation, Shape};
    use super::*;

    fn anim() -> Animation {
        let mut a = Animation::new("a");
        for k in 0..4 {
            a.push(
                k as f64,
                k,
                vec![Shape::Line { a: (0.0, 0.0), b: (k as f64, 1.0), width: 2.0, color: 0 }],
            );
        }
        a
    }

    #[test]
    fn escape_and_table() {
        assert_eq!(html_escape("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &#39;d&#39;&gt;");
        let t = table_html(
            &["name", "value <x>"],
            &[vec!["γ".into(), "0.01".into()], vec!["<i>".into(), "n/a".into()]],
        );
        assert!(t.contains("<th>value &lt;x&gt;</th>"));
        assert!(t.contains("<td class=\"num\">0.01</td>"));
        assert!(t.contains("<td>&lt;i&gt;</td>"));
        assert_eq!(t.matches("<tr>").count(), 3);
    }

    #[test]
    fn report_is_one_file_with_inline_svg_and_players() {
        let svg = "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\" height=\"10\"></svg>";
        let r = Report::new("Run <1>")
            .section(Section::new("Fig & table", "<p>text</p>").image("cap <x>", svg))
            .section(Section::new("Anim", "").animation(anim()))
            .section(Section::new("Anim 2", "").animation(anim()));
        let html = r.to_html();
        assert!(html.starts_with("<!DOCTYPE html>"));
        assert!(html.contains("<title>Run &lt;1&gt;</title>"));
        assert!(html.contains("<h2>Fig &amp; table</h2>"));
        assert!(html.contains("<figcaption>cap &lt;x&gt;</figcaption>"));
        assert!(!html.contains("<?xml"), "declaration stripped for inlining");
        assert!(html.contains("<figure>\n<svg"));
        // clip-path ids are made unique per inlined figure
        let fig = super::super::plot::Figure::new("f", "x", "y").line("s", vec![(0.0, 0.0), (1.0, 1.0)], 0);
        let r2 = Report::new("two")
            .section(Section::new("a", "").image("1", fig.to_svg()).image("2", fig.to_svg()));
        let h2 = r2.to_html();
        assert_eq!(h2.matches("id=\"plot-area-fig1\"").count(), 1);
        assert_eq!(h2.matches("id=\"plot-area-fig2\"").count(), 1);
        assert!(h2.contains("url(#plot-area-fig2)") && !h2.contains("url(#plot-area)"));
        // two players: plain ids for the first, prefixed for the second, one script
        assert_eq!(html.matches("id=\"play\"").count(), 1);
        assert_eq!(html.matches("id=\"anim2-play\"").count(), 1);
        assert_eq!(html.matches("id=\"anim2-scrub\"").count(), 1);
        assert_eq!(html.matches("window.amblerAnims = players").count(), 1);
        assert_eq!(html.matches("id=\"errors\"").count(), 1);
        assert!(html.contains("<style>"));
        assert!(!html.contains("<link") && !html.contains("src="));
        let err = r.save(std::path::Path::new("report.pdf")).unwrap_err().to_string();
        assert!(err.contains("report.pdf") && err.contains(".html"));
    }
}
