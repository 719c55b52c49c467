//! Which parts of a label are set in italic, as a textbook sets mathematics: a symbol (a
//! letter standing alone, Greek letters always, with its subscript letters) in italic;
//! words, digits, units, signs and the transpose's ᵀ upright. One rule for the PNG's labels
//! and the vector figures.

/// Whether `c` is a subscript letter (ₖ) that belongs to the symbol before it.
fn is_subscript_letter(c: char) -> bool {
    ('\u{2090}'..='\u{209C}').contains(&c)
}

fn is_greek(c: char) -> bool {
    ('\u{0370}'..='\u{03FF}').contains(&c)
}

/// A letter of a word; ᵀ and the like (modifier letters) stand apart, upright.
fn is_word_letter(c: char) -> bool {
    c.is_alphabetic() && !('\u{1D2C}'..='\u{1D6A}').contains(&c) && !is_subscript_letter(c)
}

/// Words that never follow the article "a": a lone "a" or "A" before them is a symbol.
const NOT_AFTER_AN_ARTICLE: [&str; 12] = [
    "to", "and", "or", "is", "are", "then", "by", "of", "in", "with", "as", "on",
];

/// `text` cut into runs, each with whether it is set in italic. In `prose` (captions, the
/// legend) an "a" or "A" before a word is the article, upright; elsewhere a lone letter is
/// a symbol.
pub fn italic_runs(text: &str, prose: bool) -> Vec<(&str, bool)> {
    let chars: Vec<(usize, char)> = text.char_indices().collect();
    let mut styles = vec![false; chars.len()];
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i].1;
        if !is_word_letter(c) {
            i += 1;
            continue;
        }
        let start = i;
        // A word goes on over an apostrophe between letters: the "s" of "ring's" is part of
        // the word, not a symbol.
        while i < chars.len()
            && (is_word_letter(chars[i].1)
                || (matches!(chars[i].1, '\'' | '’')
                    && chars.get(i + 1).is_some_and(|(_, c)| is_word_letter(*c))))
        {
            i += 1;
        }
        let word: String = chars[start..i].iter().map(|(_, c)| *c).collect();
        let lone = i - start == 1;
        // An article comes before its noun, never before a preposition or a verb: the "A"
        // of "from A to B" is the point.
        let next: String = chars
            .iter()
            .skip(i + 1)
            .map(|(_, c)| *c)
            .take_while(|c| c.is_alphabetic())
            .collect();
        let article = prose
            && (word == "a" || word == "A")
            && chars.get(i).is_some_and(|(_, c)| *c == ' ')
            && !next.is_empty()
            && !NOT_AFTER_AN_ARTICLE.contains(&next.as_str());
        if lone && !article {
            styles[start] = true;
            while i < chars.len() && is_subscript_letter(chars[i].1) {
                styles[i] = true;
                i += 1;
            }
        } else if i - start > 2 && matches!(chars[start + 1].1, '\'' | '’') {
            // A symbol's possessive, "x's": the symbol italic, the "'s" upright.
            styles[start] = true;
        } else {
            for (k, style) in styles.iter_mut().enumerate().take(i).skip(start) {
                *style = is_greek(chars[k].1);
            }
        }
    }
    let mut runs: Vec<(&str, bool)> = Vec::new();
    let mut run_start = 0;
    for k in 1..=chars.len() {
        if k == chars.len() || styles[k] != styles[k - 1] {
            let end = chars.get(k).map_or(text.len(), |(b, _)| *b);
            runs.push((&text[run_start..end], styles[k - 1]));
            run_start = end;
        }
    }
    runs
}

#[cfg(test)]
mod tests {
    use super::italic_runs;

    fn italic(text: &str, prose: bool) -> String {
        italic_runs(text, prose)
            .into_iter()
            .map(|(run, it)| if it { format!("<{run}>") } else { run.into() })
            .collect()
    }

    #[test]
    fn symbols_are_italic_and_words_digits_and_units_upright() {
        assert_eq!(italic("θ = 45°", false), "<θ> = 45°");
        assert_eq!(italic("θₖ = 98.4°", false), "<θₖ> = 98.4°");
        assert_eq!(italic("x", false), "<x>");
        assert_eq!(italic("C z = k", false), "<C> <z> = <k>");
        assert_eq!(italic("n′", false), "<n>′");
        assert_eq!(italic("φ − ψ = −10°", false), "<φ> − <ψ> = −10°");
        assert_eq!(
            italic("Rz(φ) and Ry(θ) turn about a axis", false),
            "Rz(<φ>) and Ry(<θ>) turn about <a> axis"
        );
        assert_eq!(
            italic("k from (R + I)/2 = k kᵀ; a turn", true),
            "<k> from (<R> + <I>)/2 = <k> <k>ᵀ; a turn"
        );
        assert_eq!(italic("", false), "");
        assert_eq!(
            italic("the inner ring's axis, Euler’s k", true),
            "the inner ring's axis, Euler’s <k>"
        );
        assert_eq!(italic("n′ and o'", false), "<n>′ and <o>'");
        assert_eq!(
            italic("From A to B, a slerp and a ZYX path", true),
            "From <A> to <B>, a slerp and a ZYX path"
        );
        assert_eq!(
            italic("x's point, C's axis", true),
            "<x>'s point, <C>'s axis"
        );
        let text = "slerp (solid): 156.8°";
        let joined: String = italic_runs(text, true).into_iter().map(|r| r.0).collect();
        assert_eq!(joined, text, "nothing lost");
    }
}
