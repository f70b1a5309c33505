//! Colours: RGBA values, their parser (hex and the CSS names), the palettes.

/// An sRGB colour with straight (not premultiplied) alpha.
///
/// ```
/// use splinefig::Color;
/// assert_eq!(Color::parse("steelblue"), Ok(Color::rgb(70, 130, 180)));
/// assert_eq!("#ff000080".parse::<Color>().map(|c| c.a), Ok(128));
/// assert!(Color::parse("#12").is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Color {
    /// Red, 0-255.
    pub r: u8,
    /// Green, 0-255.
    pub g: u8,
    /// Blue, 0-255.
    pub b: u8,
    /// Alpha, 0 (transparent) to 255 (opaque).
    pub a: u8,
}

impl Color {
    /// Fully transparent.
    pub const TRANSPARENT: Color = Color::rgba(0, 0, 0, 0);
    /// Opaque white.
    pub const WHITE: Color = Color::rgb(255, 255, 255);
    /// Opaque black.
    pub const BLACK: Color = Color::rgb(0, 0, 0);

    /// An opaque colour.
    pub const fn rgb(r: u8, g: u8, b: u8) -> Color {
        Color { r, g, b, a: 255 }
    }

    /// A colour with alpha.
    pub const fn rgba(r: u8, g: u8, b: u8, a: u8) -> Color {
        Color { r, g, b, a }
    }

    /// An opaque colour from `0xRRGGBB`.
    ///
    /// ```
    /// use splinefig::Color;
    /// assert_eq!(Color::hex(0x0072b2), Color::rgb(0x00, 0x72, 0xb2));
    /// assert_eq!(Color::parse("#0072b2"), Ok(Color::hex(0x0072b2)));
    /// ```
    pub const fn hex(v: u32) -> Color {
        Color::rgb((v >> 16) as u8, (v >> 8) as u8, v as u8)
    }

    /// Parses `#rgb`, `#rrggbb`, `#rrggbbaa`, a CSS named colour (any case) or
    /// `transparent`, and matplotlib's names: `C0`-`C9` (its default cycle, Tableau 10),
    /// `tab:blue` ... `tab:cyan`, and the letters `b g r c m y k w`.
    ///
    /// ```
    /// use splinefig::Color;
    /// assert_eq!(Color::parse("C1"), Ok(Color::hex(0xff7f0e)));
    /// assert_eq!(Color::parse("tab:blue"), Color::parse("C0"));
    /// assert_eq!(Color::parse("k"), Ok(Color::BLACK));
    /// assert_eq!(Color::parse("g"), Ok(Color::rgb(0, 128, 0))); // matplotlib's, not CSS lime
    /// ```
    pub fn parse(s: &str) -> std::result::Result<Color, String> {
        let t = s.trim();
        if let Some(c) = matplotlib_color(t) {
            return Ok(c);
        }
        if let Some(hex) = t.strip_prefix('#') {
            let digits: Option<Vec<u8>> = hex
                .chars()
                .map(|c| c.to_digit(16).map(|d| d as u8))
                .collect();
            let bad = || {
                format!(
                    "\"{s}\" is not a colour: expected #rgb, #rrggbb, #rrggbbaa or a CSS colour name"
                )
            };
            let d = digits.ok_or_else(bad)?;
            let pair = |i: usize| d[i] * 16 + d[i + 1];
            return match d.len() {
                3 => Ok(Color::rgb(d[0] * 17, d[1] * 17, d[2] * 17)),
                6 => Ok(Color::rgb(pair(0), pair(2), pair(4))),
                8 => Ok(Color::rgba(pair(0), pair(2), pair(4), pair(6))),
                _ => Err(bad()),
            };
        }
        let lower = t.to_ascii_lowercase();
        if lower == "transparent" {
            return Ok(Color::TRANSPARENT);
        }
        CSS_COLORS
            .binary_search_by(|(name, _)| name.cmp(&lower.as_str()))
            .map(|i| Color::hex(CSS_COLORS[i].1))
            .map_err(|_| {
                format!("\"{s}\" is not a colour: expected #rgb, #rrggbb, #rrggbbaa, a CSS colour name or matplotlib's C0-C9, tab:NAME or b g r c m y k w")
            })
    }

    /// `#rrggbb` or `#rrggbbaa`.
    pub fn to_hex(self) -> String {
        if self.a == 255 {
            format!("#{:02x}{:02x}{:02x}", self.r, self.g, self.b)
        } else {
            format!("#{:02x}{:02x}{:02x}{:02x}", self.r, self.g, self.b, self.a)
        }
    }
}

impl std::str::FromStr for Color {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Color, String> {
        Color::parse(s)
    }
}

/// matplotlib's colour names: `C0`-`C9`, `tab:NAME` and the one-letter colours.
fn matplotlib_color(t: &str) -> Option<Color> {
    const TAB: [&str; 10] = [
        "blue", "orange", "green", "red", "purple", "brown", "pink", "gray", "olive", "cyan",
    ];
    if let Some(d) = t.strip_prefix('C').and_then(|d| d.parse::<usize>().ok()) {
        return TABLEAU10.get(d).copied();
    }
    if let Some(name) = t.strip_prefix("tab:") {
        let name = if name == "grey" { "gray" } else { name };
        return TAB.iter().position(|n| *n == name).map(|i| TABLEAU10[i]);
    }
    Some(match t {
        "b" => Color::rgb(0, 0, 255),
        "g" => Color::rgb(0, 128, 0),
        "r" => Color::rgb(255, 0, 0),
        "c" => Color::rgb(0, 191, 191),
        "m" => Color::rgb(191, 0, 191),
        "y" => Color::rgb(191, 191, 0),
        "k" => Color::BLACK,
        "w" => Color::WHITE,
        _ => return None,
    })
}

/// The Okabe-Ito colour-blind-safe palette (Okabe and Ito 2008), in the order curves get
/// it: blue, vermillion, bluish green, orange, reddish purple, sky blue, yellow, black.
pub const PALETTE: [Color; 8] = [
    Color::hex(0x0072b2),
    Color::hex(0xd55e00),
    Color::hex(0x009e73),
    Color::hex(0xe69f00),
    Color::hex(0xcc79a7),
    Color::hex(0x56b4e9),
    Color::hex(0x000000),
    // Okabe-Ito's yellow is faint on white: last, taken by an eighth series only.
    Color::hex(0xf0e442),
];
/// The colours series take in turn (unless `--stroke-color` names them).
///
/// ```
/// use splinefig::style::Palette;
/// assert_eq!(Palette::OkabeIto.colors().len(), 8);
/// assert_eq!(Palette::Tableau10.colors()[0].to_hex(), "#1f77b4");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Palette {
    /// Okabe and Ito's eight colour-blind-safe colours.
    #[default]
    OkabeIto,
    /// Tableau 10 (matplotlib's default cycle).
    Tableau10,
    /// Greys from black to light grey for greyscale print: a monotone ramp spread over
    /// the series drawn (see [`Palette::color`]).
    Grey,
}

impl Palette {
    /// The colours, in the order series take them.
    pub fn colors(self) -> &'static [Color] {
        match self {
            Palette::OkabeIto => &PALETTE,
            Palette::Tableau10 => &TABLEAU10,
            Palette::Grey => &GREYS,
        }
    }

    /// The colour of series `s` of `count`: the colours in turn (cycling), except for
    /// [`Palette::Grey`], a ramp from black to [`LIGHTEST_GREY`] spread evenly over the
    /// `count` series, darkest first, so that greys never repeat and always darken with
    /// the series' order.
    ///
    /// ```
    /// use splinefig::{Color, style::Palette};
    /// assert_eq!(Palette::Grey.color(0, 3), Color::rgb(0, 0, 0));
    /// assert_eq!(Palette::Grey.color(2, 3), splinefig::paint::LIGHTEST_GREY);
    /// assert_eq!(Palette::OkabeIto.color(9, 3), Palette::OkabeIto.colors()[1]);
    /// ```
    pub fn color(self, s: usize, count: usize) -> Color {
        match self {
            Palette::Grey if count > 1 && s < count => {
                let v = (f64::from(LIGHTEST_GREY.r) * s as f64 / (count - 1) as f64).round() as u8;
                Color::rgb(v, v, v)
            }
            Palette::Grey if count <= 1 => GREYS[0],
            _ => {
                let p = self.colors();
                p[s % p.len()]
            }
        }
    }
}

/// The lightest grey of the grey ramp: still dark enough for a line on white paper.
pub const LIGHTEST_GREY: Color = Color::rgb(176, 176, 176);

/// Tableau 10, as matplotlib's `tab10`.
pub const TABLEAU10: [Color; 10] = [
    Color::hex(0x1f77b4),
    Color::hex(0xff7f0e),
    Color::hex(0x2ca02c),
    Color::hex(0xd62728),
    Color::hex(0x9467bd),
    Color::hex(0x8c564b),
    Color::hex(0xe377c2),
    Color::hex(0x7f7f7f),
    Color::hex(0xbcbd22),
    Color::hex(0x17becf),
];

/// Five greys for print, a monotone ramp from black to [`LIGHTEST_GREY`] (a figure spreads
/// the ramp over the series it draws: [`Palette::color`]).
pub const GREYS: [Color; 5] = [
    Color::hex(0x000000),
    Color::hex(0x2c2c2c),
    Color::hex(0x585858),
    Color::hex(0x848484),
    Color::hex(0xb0b0b0),
];
/// CSS Color Module Level 4 named colours, sorted by name.
pub(super) const CSS_COLORS: [(&str, u32); 148] = [
    ("aliceblue", 0xf0f8ff),
    ("antiquewhite", 0xfaebd7),
    ("aqua", 0x00ffff),
    ("aquamarine", 0x7fffd4),
    ("azure", 0xf0ffff),
    ("beige", 0xf5f5dc),
    ("bisque", 0xffe4c4),
    ("black", 0x000000),
    ("blanchedalmond", 0xffebcd),
    ("blue", 0x0000ff),
    ("blueviolet", 0x8a2be2),
    ("brown", 0xa52a2a),
    ("burlywood", 0xdeb887),
    ("cadetblue", 0x5f9ea0),
    ("chartreuse", 0x7fff00),
    ("chocolate", 0xd2691e),
    ("coral", 0xff7f50),
    ("cornflowerblue", 0x6495ed),
    ("cornsilk", 0xfff8dc),
    ("crimson", 0xdc143c),
    ("cyan", 0x00ffff),
    ("darkblue", 0x00008b),
    ("darkcyan", 0x008b8b),
    ("darkgoldenrod", 0xb8860b),
    ("darkgray", 0xa9a9a9),
    ("darkgreen", 0x006400),
    ("darkgrey", 0xa9a9a9),
    ("darkkhaki", 0xbdb76b),
    ("darkmagenta", 0x8b008b),
    ("darkolivegreen", 0x556b2f),
    ("darkorange", 0xff8c00),
    ("darkorchid", 0x9932cc),
    ("darkred", 0x8b0000),
    ("darksalmon", 0xe9967a),
    ("darkseagreen", 0x8fbc8f),
    ("darkslateblue", 0x483d8b),
    ("darkslategray", 0x2f4f4f),
    ("darkslategrey", 0x2f4f4f),
    ("darkturquoise", 0x00ced1),
    ("darkviolet", 0x9400d3),
    ("deeppink", 0xff1493),
    ("deepskyblue", 0x00bfff),
    ("dimgray", 0x696969),
    ("dimgrey", 0x696969),
    ("dodgerblue", 0x1e90ff),
    ("firebrick", 0xb22222),
    ("floralwhite", 0xfffaf0),
    ("forestgreen", 0x228b22),
    ("fuchsia", 0xff00ff),
    ("gainsboro", 0xdcdcdc),
    ("ghostwhite", 0xf8f8ff),
    ("gold", 0xffd700),
    ("goldenrod", 0xdaa520),
    ("gray", 0x808080),
    ("green", 0x008000),
    ("greenyellow", 0xadff2f),
    ("grey", 0x808080),
    ("honeydew", 0xf0fff0),
    ("hotpink", 0xff69b4),
    ("indianred", 0xcd5c5c),
    ("indigo", 0x4b0082),
    ("ivory", 0xfffff0),
    ("khaki", 0xf0e68c),
    ("lavender", 0xe6e6fa),
    ("lavenderblush", 0xfff0f5),
    ("lawngreen", 0x7cfc00),
    ("lemonchiffon", 0xfffacd),
    ("lightblue", 0xadd8e6),
    ("lightcoral", 0xf08080),
    ("lightcyan", 0xe0ffff),
    ("lightgoldenrodyellow", 0xfafad2),
    ("lightgray", 0xd3d3d3),
    ("lightgreen", 0x90ee90),
    ("lightgrey", 0xd3d3d3),
    ("lightpink", 0xffb6c1),
    ("lightsalmon", 0xffa07a),
    ("lightseagreen", 0x20b2aa),
    ("lightskyblue", 0x87cefa),
    ("lightslategray", 0x778899),
    ("lightslategrey", 0x778899),
    ("lightsteelblue", 0xb0c4de),
    ("lightyellow", 0xffffe0),
    ("lime", 0x00ff00),
    ("limegreen", 0x32cd32),
    ("linen", 0xfaf0e6),
    ("magenta", 0xff00ff),
    ("maroon", 0x800000),
    ("mediumaquamarine", 0x66cdaa),
    ("mediumblue", 0x0000cd),
    ("mediumorchid", 0xba55d3),
    ("mediumpurple", 0x9370db),
    ("mediumseagreen", 0x3cb371),
    ("mediumslateblue", 0x7b68ee),
    ("mediumspringgreen", 0x00fa9a),
    ("mediumturquoise", 0x48d1cc),
    ("mediumvioletred", 0xc71585),
    ("midnightblue", 0x191970),
    ("mintcream", 0xf5fffa),
    ("mistyrose", 0xffe4e1),
    ("moccasin", 0xffe4b5),
    ("navajowhite", 0xffdead),
    ("navy", 0x000080),
    ("oldlace", 0xfdf5e6),
    ("olive", 0x808000),
    ("olivedrab", 0x6b8e23),
    ("orange", 0xffa500),
    ("orangered", 0xff4500),
    ("orchid", 0xda70d6),
    ("palegoldenrod", 0xeee8aa),
    ("palegreen", 0x98fb98),
    ("paleturquoise", 0xafeeee),
    ("palevioletred", 0xdb7093),
    ("papayawhip", 0xffefd5),
    ("peachpuff", 0xffdab9),
    ("peru", 0xcd853f),
    ("pink", 0xffc0cb),
    ("plum", 0xdda0dd),
    ("powderblue", 0xb0e0e6),
    ("purple", 0x800080),
    ("rebeccapurple", 0x663399),
    ("red", 0xff0000),
    ("rosybrown", 0xbc8f8f),
    ("royalblue", 0x4169e1),
    ("saddlebrown", 0x8b4513),
    ("salmon", 0xfa8072),
    ("sandybrown", 0xf4a460),
    ("seagreen", 0x2e8b57),
    ("seashell", 0xfff5ee),
    ("sienna", 0xa0522d),
    ("silver", 0xc0c0c0),
    ("skyblue", 0x87ceeb),
    ("slateblue", 0x6a5acd),
    ("slategray", 0x708090),
    ("slategrey", 0x708090),
    ("snow", 0xfffafa),
    ("springgreen", 0x00ff7f),
    ("steelblue", 0x4682b4),
    ("tan", 0xd2b48c),
    ("teal", 0x008080),
    ("thistle", 0xd8bfd8),
    ("tomato", 0xff6347),
    ("turquoise", 0x40e0d0),
    ("violet", 0xee82ee),
    ("wheat", 0xf5deb3),
    ("white", 0xffffff),
    ("whitesmoke", 0xf5f5f5),
    ("yellow", 0xffff00),
    ("yellowgreen", 0x9acd32),
];
