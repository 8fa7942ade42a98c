//! Self-contained HTML player for an [`Animation`]: one file, no network,
//! no external scripts or fonts.
//!
//! The frames are embedded as JSON (`<script type="application/json"
//! class="ambler-data">`, shapes already in pixel coordinates, the ground in
//! world coordinates plus each frame's camera) and drawn on a `<canvas>` by
//! inline JavaScript. Controls: `#play` (play/pause), `#scrub` (range
//! slider), `#speed` (0.25×…4×), `#readout` (`t = 1.23 s  step 4`).
//!
//! Page hooks for automated checks:
//! * `window.amblerAnim = { frame(), playing(), count(), play(), pause(), seek(i) }`
//!   (the first player on the page), `window.amblerAnims` (all players);
//! * `?autoplay=1` in the URL starts every player and keeps
//!   `<pre id="ambler-status">` and `document.title` up to date
//!   (`frame=N advanced=M playing=1 players=K images=B/T errors=E`);
//! * script errors, unhandled rejections and `console.error` calls are
//!   collected in the hidden `<pre id="errors">`.
//!
//! Several players can share a page (see [`Report`](super::report::Report)):
//! the first uses the plain ids above, player `k ≥ 2` prefixes them with
//! `anim{k}-` (e.g. `anim2-play`). The script is included once per page.

use std::fmt::Write as _;
use std::path::Path;

use serde_json::{Value, json};

use super::error::VizError;
use super::io::{extension_of, write_atomic};
use super::palette;
use super::scene::{Animation, Camera, Shape, dims, frame_views, panel_cameras, panel_columns};
use super::svgutil::xml_escape;

fn r1(v: f64) -> f64 {
    (v * 10.0).round() / 10.0
}
fn r4(v: f64) -> f64 {
    (v * 1e4).round() / 1e4
}

fn shape_json(s: &Shape, cam: &Camera) -> Option<Value> {
    if !s.is_finite() {
        return None;
    }
    Some(match s {
        Shape::Line { a, b, width, color } => {
            let (a, b) = (cam.p(*a), cam.p(*b));
            json!([
                "L",
                r1(a.0),
                r1(a.1),
                r1(b.0),
                r1(b.1),
                r1(width.max(0.0)),
                color % palette::PALETTE.len()
            ])
        }
        Shape::Circle { c, r, fill, color } => {
            let c = cam.p(*c);
            json!([
                "C",
                r1(c.0),
                r1(c.1),
                r1((r.abs() * cam.k).min(1e5)),
                u8::from(*fill),
                color % palette::PALETTE.len()
            ])
        }
        Shape::Arc { c, r, start, end, width, color } => {
            let c = cam.p(*c);
            json!([
                "A",
                r1(c.0),
                r1(c.1),
                r1((r.abs() * cam.k).min(1e5)),
                r4(*start),
                r4(*end),
                r1(width.max(0.0)),
                color % palette::PALETTE.len()
            ])
        }
        Shape::Polygon { points, fill_color } => {
            let flat: Vec<f64> = points
                .iter()
                .flat_map(|p| {
                    let q = cam.p(*p);
                    [r1(q.0), r1(q.1)]
                })
                .collect();
            json!(["P", flat, fill_color % palette::PALETTE.len()])
        }
        Shape::Text { at, text } => {
            let p = cam.p(*at);
            json!(["T", r1(p.0), r1(p.1), text])
        }
    })
}

/// One frame's entry: its time, step, camera and shapes in pixels.
fn frame_json(time: f64, step: usize, cam: &Camera, shapes: &[Shape]) -> Value {
    let shapes: Vec<Value> = shapes.iter().filter_map(|s| shape_json(s, cam)).collect();
    json!({
        "t": if time.is_finite() { time } else { 0.0 },
        "s": step,
        "cam": [cam.xmin, cam.ymin, cam.k],
        "g": shapes,
    })
}

fn ground_json(ground: &[(f64, f64)]) -> Vec<Value> {
    ground.iter().filter(|p| p.0.is_finite() && p.1.is_finite()).map(|p| json!([p.0, p.1])).collect()
}

/// The panels beside the main view: each drawn by the player as a page of its own (its
/// frames, cameras shifted to its column, ground), clipped to its column, its title a text.
fn panels_json(anim: &Animation) -> Vec<Value> {
    let cams = panel_cameras(anim);
    panel_columns(anim)
        .into_iter()
        .zip(&cams)
        .enumerate()
        .map(|(k, ((x0, pw), cams))| {
            let frames: Vec<Value> = anim
                .frames
                .iter()
                .zip(cams)
                .map(|(f, cam)| {
                    let mut v =
                        frame_json(f.time, f.step, cam, f.beside.get(k).map_or(&[], |s| s.as_slice()));
                    if let Some(g) = v["g"].as_array_mut() {
                        g.push(json!(["T", x0 + 10, 22, anim.panels[k].title]));
                    }
                    v
                })
                .collect();
            json!({
                "title": anim.panels[k].title,
                "unit": anim.time_unit,
                "x": x0,
                "width": pw,
                "ground": ground_json(&anim.panels[k].ground),
                "frames": frames,
            })
        })
        .collect()
}

/// The JSON document the player draws from (also handy for tests).
pub fn animation_json(anim: &Animation) -> Value {
    let (w, h) = dims(anim);
    let views = frame_views(anim);
    let frames: Vec<Value> = anim
        .frames
        .iter()
        .zip(&views)
        .map(|(f, v)| frame_json(f.time, f.step, &Camera::new(*v, anim.width.clamp(16, 4096), h), &f.shapes))
        .collect();
    let fps = if anim.fps.is_finite() && anim.fps > 0.0 { anim.fps } else { 30.0 };
    let mut doc = json!({
        "title": anim.title,
        "unit": anim.time_unit,
        "fps": fps,
        "width": w,
        "height": h,
        "palette": (0..palette::PALETTE.len()).map(palette::hex).collect::<Vec<_>>(),
        "ground": ground_json(&anim.ground),
        "frames": frames,
    });
    if !anim.panels.is_empty() {
        doc["panels"] = Value::Array(panels_json(anim));
    }
    doc
}

/// JSON text safe inside a `<script>` element.
fn script_safe_json(v: &Value) -> String {
    v.to_string().replace('<', "\\u003c").replace('>', "\\u003e").replace('&', "\\u0026")
}

/// CSS for players and the page hooks (include once per page).
pub(crate) const PLAYER_CSS: &str = "\
.ambler-player{display:inline-block;margin:8px 0;font-family:'DejaVu Sans',Verdana,Arial,sans-serif}
.ambler-player canvas{display:block;border:1px solid #ccc;background:#fff;max-width:100%;height:auto}
.ambler-controls{display:flex;align-items:center;gap:10px;margin-top:6px;font-size:14px}
.ambler-controls button{min-width:70px;padding:3px 10px}
.ambler-controls input[type=range]{flex:1;min-width:120px}
.ambler-readout{font-variant-numeric:tabular-nums;white-space:pre;min-width:170px}
";

/// Error capture; must come first in `<head>` (include once per page).
pub(crate) const SUPPORT_HEAD_SCRIPT: &str = r#"<script>
(function(){
  var errs = [];
  window.amblerErrors = errs;
  function rec(m){
    errs.push(String(m));
    var el = document.getElementById('errors');
    if (el) el.textContent = errs.join('\n');
  }
  window.addEventListener('error', function(e){
    rec('error: ' + (e.message || e) + (e.filename ? ' at ' + e.filename + ':' + e.lineno : ''));
  });
  window.addEventListener('unhandledrejection', function(e){ rec('unhandled rejection: ' + e.reason); });
  var ce = console.error;
  console.error = function(){
    rec('console.error: ' + Array.prototype.join.call(arguments, ' '));
    return ce.apply(console, arguments);
  };
})();
</script>
"#;

/// Player code plus the status hook (include once per page, at the end of `<body>`).
const PLAYER_SCRIPT: &str = r#"<script>
(function(){
  'use strict';
  var players = [];
  function Player(root){
    var pre = root.getAttribute('data-prefix') || '';
    var data = JSON.parse(root.querySelector('script.ambler-data').textContent);
    var canvas = root.querySelector('canvas');
    var ctx = canvas.getContext('2d');
    function el(id){ return document.getElementById(pre + id); }
    var playBtn = el('play'), scrub = el('scrub'), speed = el('speed'), readout = el('readout');
    var n = data.frames.length, cur = 0, pos = 0, playing = false, last = 0, timer = null, advanced = 0;
    var W = data.width, H = data.height, pal = data.palette;
    var FONT = "'DejaVu Sans', Verdana, Arial, sans-serif";
    function col(i){ return pal[((i % pal.length) + pal.length) % pal.length]; }
    function label(f){ return 't = ' + f.t.toFixed(2) + ' ' + (data.unit || 's') + '  step ' + f.s; }
    function draw(i){
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.fillStyle = '#ffffff';
      ctx.fillRect(0, 0, W, H);
      var f = data.frames[i];
      if (!f) { readout.textContent = 'no frames'; return; }
      var cx = f.cam[0], cy = f.cam[1], k = f.cam[2];
      var g = data.ground;
      if (g.length >= 2) {
        ctx.beginPath();
        for (var j = 0; j < g.length; j++) {
          var gx = (g[j][0] - cx) * k, gy = H - (g[j][1] - cy) * k;
          if (j === 0) ctx.moveTo(gx, gy); else ctx.lineTo(gx, gy);
        }
        var lastX = (g[g.length - 1][0] - cx) * k, firstX = (g[0][0] - cx) * k;
        ctx.save();
        ctx.lineTo(lastX, H + 10); ctx.lineTo(firstX, H + 10); ctx.closePath();
        ctx.fillStyle = '#ebe6dc'; ctx.fill();
        ctx.restore();
        ctx.beginPath();
        for (var m = 0; m < g.length; m++) {
          var hx = (g[m][0] - cx) * k, hy = H - (g[m][1] - cy) * k;
          if (m === 0) ctx.moveTo(hx, hy); else ctx.lineTo(hx, hy);
        }
        ctx.strokeStyle = '#6b5f4f'; ctx.lineWidth = 2; ctx.stroke();
      }
      ctx.lineCap = 'round';
      for (var s = 0; s < f.g.length; s++) {
        var sh = f.g[s];
        switch (sh[0]) {
          case 'L':
            ctx.beginPath(); ctx.moveTo(sh[1], sh[2]); ctx.lineTo(sh[3], sh[4]);
            ctx.strokeStyle = col(sh[6]); ctx.lineWidth = sh[5]; ctx.stroke(); break;
          case 'C':
            ctx.beginPath(); ctx.arc(sh[1], sh[2], sh[3], 0, 2 * Math.PI);
            if (sh[4]) { ctx.fillStyle = col(sh[5]); ctx.fill(); }
            else { ctx.strokeStyle = col(sh[5]); ctx.lineWidth = 2; ctx.stroke(); }
            break;
          case 'A':
            ctx.beginPath(); ctx.arc(sh[1], sh[2], sh[3], -sh[4], -sh[5], sh[5] > sh[4]);
            ctx.strokeStyle = col(sh[7]); ctx.lineWidth = sh[6]; ctx.stroke(); break;
          case 'P':
            var p = sh[1];
            if (p.length >= 4) {
              ctx.beginPath(); ctx.moveTo(p[0], p[1]);
              for (var q = 2; q + 1 < p.length; q += 2) ctx.lineTo(p[q], p[q + 1]);
              ctx.closePath(); ctx.fillStyle = col(sh[2]); ctx.fill();
            }
            break;
          case 'T':
            ctx.font = '14px ' + FONT; ctx.fillStyle = '#222222'; ctx.fillText(sh[3], sh[1], sh[2]); break;
        }
      }
      ctx.font = '16px ' + FONT; ctx.fillStyle = '#111111'; ctx.fillText(data.title, 10, 22);
      ctx.font = '14px ' + FONT; ctx.fillStyle = '#333333'; ctx.fillText(label(f), 10, 42);
      readout.textContent = label(f);
    }
    function show(i){
      if (n === 0) { draw(0); return; }
      i = Math.max(0, Math.min(n - 1, i | 0));
      if (i !== cur && playing) advanced++;
      cur = i; scrub.value = String(i); draw(i);
    }
    function rate(){ return data.fps * (parseFloat(speed.value) || 1); }
    function schedule(){ timer = setTimeout(tick, Math.max(8, 1000 / Math.min(60, rate()))); }
    function tick(){
      timer = null;
      if (!playing) return;
      var now = performance.now();
      pos += (now - last) / 1000 * rate();
      last = now;
      if (pos >= n) pos = pos % n;
      show(Math.floor(pos));
      schedule();
    }
    function play(){
      if (playing || n < 2) return;
      playing = true; last = performance.now(); pos = cur;
      playBtn.textContent = 'Pause'; schedule();
    }
    function pause(){
      playing = false; playBtn.textContent = 'Play';
      if (timer !== null) { clearTimeout(timer); timer = null; }
    }
    scrub.min = '0'; scrub.max = String(Math.max(0, n - 1)); scrub.step = '1';
    if (n < 2) { playBtn.disabled = true; scrub.disabled = true; }
    playBtn.addEventListener('click', function(){ if (playing) pause(); else play(); });
    scrub.addEventListener('input', function(){ pos = parseInt(scrub.value, 10) || 0; show(pos); });
    speed.addEventListener('change', function(){ if (playing) { last = performance.now(); } });
    show(0);
    return {
      frame: function(){ return cur; },
      playing: function(){ return playing; },
      count: function(){ return n; },
      advanced: function(){ return advanced; },
      play: play, pause: pause,
      seek: function(i){ pos = i; show(i); }
    };
  }
  var roots = document.querySelectorAll('.ambler-player');
  for (var i = 0; i < roots.length; i++) players.push(Player(roots[i]));
  window.amblerAnims = players;
  window.amblerAnim = players[0] || { frame: function(){ return -1; }, playing: function(){ return false; },
    count: function(){ return 0; }, advanced: function(){ return 0; }, play: function(){}, pause: function(){}, seek: function(){} };
  var auto = /[?&]autoplay=1(&|$)/.test(location.search);
  function status(){
    var imgs = document.images, bad = 0;
    for (var j = 0; j < imgs.length; j++) if (!imgs[j].complete || imgs[j].naturalWidth === 0) bad++;
    var a = window.amblerAnim;
    var txt = 'frame=' + a.frame() + ' advanced=' + a.advanced() + ' playing=' + (a.playing() ? 1 : 0) +
      ' players=' + players.length + ' images=' + bad + '/' + imgs.length +
      ' errors=' + (window.amblerErrors ? window.amblerErrors.length : 0);
    var st = document.getElementById('ambler-status');
    if (st) st.textContent = txt;
    if (auto) document.title = 'frame ' + a.frame() + ' advanced ' + a.advanced();
  }
  if (auto) {
    players.forEach(function(p){ p.play(); });
    setInterval(status, 100);
  }
  window.addEventListener('load', status);
  status();
})();
</script>
"#;

/// Where the player draws the panels beside the main view: after its shapes, before its
/// title and readout.
const PANELS_ANCHOR: &str =
    "      ctx.font = '16px ' + FONT; ctx.fillStyle = '#111111'; ctx.fillText(data.title, 10, 22);\n";

/// Drawing of the panels: each panel's data is drawn by the same `draw` as the main view's,
/// clipped to the panel's column (its cameras are already shifted there).
const PANELS_SCRIPT: &str = r#"      if (data.panels) {
        var whole = data;
        for (var pj = 0; pj < whole.panels.length; pj++) {
          var pn = whole.panels[pj];
          ctx.save();
          ctx.beginPath(); ctx.rect(pn.x, 0, pn.width, H); ctx.clip();
          data = pn;
          try { draw(i); } finally { data = whole; }
          ctx.restore();
          ctx.beginPath(); ctx.moveTo(pn.x + 0.5, 0); ctx.lineTo(pn.x + 0.5, H);
          ctx.strokeStyle = '#cccccc'; ctx.lineWidth = 1; ctx.stroke();
        }
      }
"#;

/// The player code for a page; with `panels`, it also draws views beside the main one (a
/// page without them gets the plain player, byte for byte).
pub(crate) fn player_script(panels: bool) -> std::borrow::Cow<'static, str> {
    if panels {
        PLAYER_SCRIPT.replacen(PANELS_ANCHOR, &format!("{PANELS_SCRIPT}{PANELS_ANCHOR}"), 1).into()
    } else {
        PLAYER_SCRIPT.into()
    }
}

/// Hidden elements the page hooks write into (include once per page).
pub(crate) const STATUS_ELEMENTS: &str =
    "<pre id=\"errors\" hidden></pre>\n<pre id=\"ambler-status\" hidden></pre>\n";

/// Markup of one player: canvas, controls and the embedded frame data.
/// `prefix` is prepended to the control ids (`""` for the first player).
pub(crate) fn player_markup(anim: &Animation, prefix: &str) -> String {
    let (w, h) = dims(anim);
    let data = animation_json(anim);
    let nframes = anim.frames.len();
    let p = xml_escape(prefix);
    let mut out = String::new();
    let _ = write!(
        out,
        "<div class=\"ambler-player\" data-prefix=\"{p}\" data-frames=\"{nframes}\">\n\
         <canvas width=\"{w}\" height=\"{h}\" aria-label=\"{title}\"></canvas>\n\
         <div class=\"ambler-controls\">\n\
         <button type=\"button\" id=\"{p}play\">Play</button>\n\
         <input type=\"range\" id=\"{p}scrub\" min=\"0\" max=\"{max}\" step=\"1\" value=\"0\" aria-label=\"frame\">\n\
         <label>speed <select id=\"{p}speed\">\
         <option value=\"0.25\">0.25×</option><option value=\"0.5\">0.5×</option>\
         <option value=\"1\" selected>1×</option><option value=\"2\">2×</option><option value=\"4\">4×</option>\
         </select></label>\n\
         <span class=\"ambler-readout\" id=\"{p}readout\"></span>\n\
         </div>\n\
         <script type=\"application/json\" class=\"ambler-data\">{json}</script>\n\
         </div>\n",
        title = xml_escape(&anim.title),
        max = nframes.saturating_sub(1),
        json = script_safe_json(&data),
    );
    out
}

/// One self-contained HTML page playing the animation.
pub fn to_html(anim: &Animation) -> String {
    let title = xml_escape(&anim.title);
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>{title}</title>\n{SUPPORT_HEAD_SCRIPT}<style>\nbody{{font-family:'DejaVu Sans',Verdana,Arial,sans-serif;margin:16px;color:#222}}\n{PLAYER_CSS}</style>\n\
         </head>\n<body>\n{player}{STATUS_ELEMENTS}{script}</body>\n</html>\n",
        player = player_markup(anim, ""),
        script = player_script(!anim.panels.is_empty()),
    )
}

/// Saves the animation as `.gif` or `.html` (by extension), atomically.
pub fn save_animation(anim: &Animation, path: &Path) -> Result<(), VizError> {
    let bytes = match extension_of(path, &["gif", "html"])?.as_str() {
        "gif" => super::gif::to_gif(anim)?,
        _ => to_html(anim).into_bytes(),
    };
    write_atomic(path, &bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn anim(n: usize) -> Animation {
        let mut a = Animation::new("walker </script><b>");
        for k in 0..n {
            a.push(
                k as f64 * 0.1,
                k / 3,
                vec![
                    Shape::Line { a: (0.0, 0.0), b: (0.1 * k as f64, 1.0), width: 3.0, color: 0 },
                    Shape::Circle { c: (f64::NAN, 1.0), r: 0.1, fill: true, color: 1 },
                    Shape::Text { at: (0.0, 1.2), text: "</script>".into() },
                ],
            );
        }
        a.ground = vec![(-1.0, 0.0), (2.0, -0.1)];
        a
    }

    /// The JSON inside the page's data script.
    fn embedded_json(html: &str) -> Value {
        let start = html.find("class=\"ambler-data\">").unwrap() + "class=\"ambler-data\">".len();
        let end = start + html[start..].find("</script>").unwrap();
        serde_json::from_str(&html[start..end]).unwrap()
    }

    #[test]
    fn page_has_controls_and_frames() {
        let html = to_html(&anim(7));
        for id in ["id=\"play\"", "id=\"scrub\"", "id=\"speed\"", "id=\"readout\"", "id=\"errors\""] {
            assert!(html.contains(id), "{id}");
        }
        for speed in ["0.25", "0.5", "1", "2", "4"] {
            assert!(html.contains(&format!("<option value=\"{speed}\"")), "{speed}");
        }
        assert!(html.contains("window.amblerAnim ="));
        assert!(html.contains("data-frames=\"7\""));
        let v = embedded_json(&html);
        assert_eq!(v["frames"].as_array().unwrap().len(), 7);
        assert_eq!(v["frames"][4]["s"], 1);
        // the non-finite circle was dropped, line + text kept
        assert_eq!(v["frames"][0]["g"].as_array().unwrap().len(), 2);
        assert_eq!(v["frames"][0]["g"][1][3], "</script>");
        // nothing can close the script early, no external resources
        assert_eq!(html.matches("</script>").count(), 3);
        assert!(!html.contains("src=") && !html.contains("http://") && !html.contains("https://"));
        assert!(html.contains("<title>walker &lt;/script&gt;&lt;b&gt;</title>"));
    }

    #[test]
    fn panels_are_drawn_beside_the_main_view_and_only_where_there_are_some() {
        // without panels: the plain player and no panel data
        let plain = to_html(&anim(3));
        assert!(plain.contains(PLAYER_SCRIPT) && !plain.contains("data.panels"));
        assert!(embedded_json(&plain).get("panels").is_none());
        assert_eq!(player_script(false), PLAYER_SCRIPT);
        // the panels' drawing goes in once, before the main title
        assert_eq!(PLAYER_SCRIPT.matches(PANELS_ANCHOR).count(), 1);
        let script = player_script(true);
        assert_eq!(script.len(), PLAYER_SCRIPT.len() + PANELS_SCRIPT.len());
        assert!(script.find("data.panels").unwrap() < script.find(PANELS_ANCHOR).unwrap());

        let mut a = anim(3);
        a.panels.push(super::super::scene::Panel {
            title: "front".into(),
            width: 200,
            ground: vec![(-1.0, 0.0), (1.0, 0.0)],
            view: Some((-1.0, 1.0, -0.5, 1.5)),
        });
        for f in &mut a.frames {
            f.beside = vec![vec![Shape::Line { a: (-1.0, 0.0), b: (1.0, 1.0), width: 3.0, color: 0 }]];
        }
        let html = to_html(&a);
        assert!(html.contains("data.panels") && html.contains("width=\"840\""));
        let v = embedded_json(&html);
        assert_eq!(v["width"], 840);
        // the main camera still fills the main view's 640 px
        let main = &v["frames"][0]["cam"];
        assert_eq!(main, &animation_json(&anim(3))["frames"][0]["cam"]);
        let p = &v["panels"][0];
        assert_eq!((p["x"].as_u64(), p["width"].as_u64()), (Some(640), Some(200)));
        // the view -1..1 across 200 px: the line's ends at the panel's edges, its title a text
        let g = &p["frames"][1]["g"];
        assert_eq!((g[0][1].as_f64(), g[0][3].as_f64()), (Some(640.0), Some(840.0)));
        assert_eq!(g[1], json!(["T", 650, 22, "front"]));
    }

    #[test]
    fn empty_animation_page_is_valid() {
        let html = to_html(&Animation::new("nothing"));
        assert_eq!(embedded_json(&html)["frames"].as_array().unwrap().len(), 0);
        assert!(html.contains("max=\"0\""));
    }

    #[test]
    fn save_animation_by_extension() {
        let dir = std::env::temp_dir().join(format!("ambler-viz-anim-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let a = anim(3);
        let err = save_animation(&a, &dir.join("walk.mp4")).unwrap_err().to_string();
        assert!(err.contains("walk.mp4") && err.contains(".gif") && err.contains(".html"), "{err}");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0);
        save_animation(&a, &dir.join("walk.html")).unwrap();
        save_animation(&a, &dir.join("walk.gif")).unwrap();
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2);
        assert!(std::fs::read(dir.join("walk.gif")).unwrap().starts_with(b"GIF89a"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
