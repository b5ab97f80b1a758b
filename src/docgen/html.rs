//! The small HTML subset of `Documentation(info = ...)` strings as Markdown: paragraphs,
//! lists, `code`, `em`, `strong`, headings, `pre` and `br`; other tags are dropped. Entities
//! stay entities in running text (Markdown reads them) and are decoded inside code, where
//! Markdown would show them literally. Pure function of the text.

/// The Markdown for an HTML documentation string.
pub fn to_markdown(html: &str) -> String {
    let mut out = String::new();
    let mut rest = html;
    let mut pre = false;
    let mut code = false;
    while let Some(open) = rest.find('<') {
        push_text(&mut out, &rest[..open], pre || code);
        let Some(close) = rest[open..].find('>') else {
            push_text(&mut out, &rest[open..], pre || code);
            rest = "";
            break;
        };
        let tag = &rest[open + 1..open + close];
        rest = &rest[open + close + 1..];
        let (closing, name) = match tag.strip_prefix('/') {
            Some(t) => (true, tag_name(t)),
            None => (false, tag_name(tag)),
        };
        match name.as_str() {
            "pre" => pre = !closing,
            "code" | "tt" if !pre => code = !closing,
            _ => {}
        }
        out.push_str(tag_markdown(&name, closing));
    }
    push_text(&mut out, rest, pre || code);
    tidy(&out)
}

fn tag_name(tag: &str) -> String {
    tag.split(|c: char| c.is_whitespace() || c == '/')
        .next()
        .unwrap_or_default()
        .to_ascii_lowercase()
}

fn tag_markdown(name: &str, closing: bool) -> &'static str {
    match (name, closing) {
        ("p" | "ul" | "ol" | "div", _) => "\n\n",
        ("li", false) => "\n- ",
        ("code" | "tt", _) => "`",
        ("em" | "i", _) => "*",
        ("strong" | "b", _) => "**",
        ("h1" | "h2" | "h3" | "h4" | "h5" | "h6", false) => "\n\n**",
        ("h1" | "h2" | "h3" | "h4" | "h5" | "h6", true) => "**\n\n",
        ("pre", false) => "\n\n```\n",
        ("pre", true) => "\n```\n\n",
        ("br", _) => "\n",
        _ => "",
    }
}

/// Text between tags: verbatim with entities decoded inside code, otherwise with the
/// characters Markdown would take for emphasis or code escaped (`|` only matters in tables,
/// which documentation text never enters).
fn push_text(out: &mut String, text: &str, literal: bool) {
    if literal {
        out.push_str(&decode_entities(text));
        return;
    }
    for c in text.chars() {
        match c {
            '*' | '`' => {
                out.push('\\');
                out.push(c);
            }
            c => out.push(c),
        }
    }
}

fn decode_entities(text: &str) -> String {
    text.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&nbsp;", " ")
        .replace("&le;", "\u{2264}")
        .replace("&ge;", "\u{2265}")
        .replace("&amp;", "&")
}

/// Lines trimmed outside code blocks (indentation would make Markdown code), at most one
/// empty line in a row, no empty lines at the ends.
fn tidy(text: &str) -> String {
    let mut lines: Vec<&str> = Vec::new();
    let mut in_fence = false;
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            in_fence = !in_fence;
            lines.push(line.trim());
            continue;
        }
        let line = if in_fence {
            line.trim_end()
        } else {
            line.trim()
        };
        if line.is_empty() && lines.last().is_none_or(|l| l.is_empty()) && !in_fence {
            continue;
        }
        // Items of one list stay together (a tight list).
        let n = lines.len();
        if line.starts_with("- ")
            && n >= 2
            && lines[n - 1].is_empty()
            && lines[n - 2].starts_with("- ")
        {
            lines.pop();
        }
        lines.push(line);
    }
    while lines.last().is_some_and(|l| l.is_empty()) {
        lines.pop();
    }
    lines.join("\n")
}

#[cfg(test)]
mod tests {
    use super::to_markdown;

    #[test]
    fn paragraphs_lists_code_and_entities() {
        let html = "<html>\n<p>y = k u for t &lt; T, <code>a &lt; b</code>.</p>\n<ul>\n<li>one *</li>\n<li>two</li>\n</ul>\n</html>";
        assert_eq!(
            to_markdown(html),
            "y = k u for t &lt; T, `a < b`.\n\n- one \\*\n- two"
        );
    }

    #[test]
    fn pre_keeps_its_lines() {
        let html = "<p>a</p>\n<pre>  E = x\n  F = y</pre>";
        assert_eq!(to_markdown(html), "a\n\n```\n  E = x\n  F = y\n```");
    }
}
