//! Turns a TOML / serde error into "`key.path`: message (line L, column C)".

/// The key path at byte `offset` of `text`: the last `[section]` header before it and the
/// key(s) on its line (inline tables included: `pd = { kp = … }` → `controllers.pd.kp`).
pub(crate) fn key_path(text: &str, offset: usize) -> String {
    let offset = offset.min(text.len());
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let section = text[..line_start]
        .lines()
        .rev()
        .map(str::trim)
        .find(|l| l.starts_with('['))
        .map(|l| {
            let end = l.find(']').unwrap_or(l.len());
            l[..end].trim_start_matches('[').trim().to_string()
        });
    let line = &text[line_start..offset];
    let line = line.split('#').next().unwrap_or("");
    let mut keys: Vec<String> = Vec::new();
    if !line.trim_start().starts_with('[') {
        // Every `name =` before the offset that is still open (not closed by `,` or `}`);
        // when the offset sits on a key itself (an unknown field), that key ends the path.
        let parts: Vec<&str> = line.split('{').collect();
        for (n, part) in parts.iter().enumerate() {
            let seg = part.rsplit(',').next().unwrap_or(part);
            match seg.find('=') {
                Some(eq) => {
                    let k = seg[..eq].trim().trim_matches('"');
                    if !k.is_empty() {
                        keys.push(k.to_string());
                    }
                }
                None if n + 1 == parts.len() => {
                    let tail = text[offset..].lines().next().unwrap_or("");
                    let k = tail.split(['=', ',', '}']).next().unwrap_or("").trim();
                    if !k.is_empty() {
                        keys.push(k.trim_matches('"').to_string());
                    }
                }
                None => {}
            }
        }
    }
    let mut path: Vec<String> = section.into_iter().filter(|s| !s.is_empty()).collect();
    path.extend(keys);
    path.join(".")
}

/// Where a TOML error is: the key path (empty when unknown) and the 1-based line and column.
pub(crate) fn locate(e: &toml::de::Error, text: &str) -> Option<(String, usize, usize)> {
    let span = e.span()?;
    let before = &text[..span.start.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
    Some((key_path(text, span.start), line, col))
}

/// A one-line description of a TOML error: key path, message, line and column.
pub(crate) fn describe(e: &toml::de::Error, text: &str) -> String {
    let msg = e.message().trim().replace('\n', " ");
    match locate(e, text) {
        Some((key, line, col)) if key.is_empty() => format!("{msg} (line {line}, column {col})"),
        Some((key, line, col)) => format!("`{key}`: {msg} (line {line}, column {col})"),
        None => msg,
    }
}

/// Deserialises an experiment text; a TOML or type error becomes [`ExperimentError::Toml`]
/// with the key, line and column, inside [`ExperimentError::InFile`] naming `source`.
pub(crate) fn from_toml<T: serde::de::DeserializeOwned>(
    text: &str,
    source: &str,
) -> crate::error::Result<T> {
    use crate::error::ExperimentError;
    toml::from_str(text).map_err(|e| {
        let (key, line, column) = match locate(&e, text) {
            Some((key, line, column)) => {
                ((!key.is_empty()).then_some(key), Some(line), Some(column))
            }
            None => (None, None, None),
        };
        ExperimentError::InFile {
            file: source.to_string(),
            cause: Box::new(ExperimentError::Toml {
                message: describe(&e, text),
                key,
                line,
                column,
            }),
        }
    })
}
