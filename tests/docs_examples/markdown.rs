//! The `$ ambler ...` examples of a Markdown file: fenced blocks whose first line is a
//! command, each command followed by the output it prints.

use std::path::{Path, PathBuf};

/// The prompt that starts a command line in a documented block.
pub const PROMPT: &str = "$ ";

/// A trailing comment starting with this marks a command the tests do not run
/// (`$ ambler sweep ... # not run: takes a minute`).
pub const NOT_RUN: &str = "not run";

/// One command of a block and the output the documentation shows for it.
#[derive(Debug, Clone)]
pub struct Example {
    pub file: PathBuf,
    /// 0-based index of the `$ ambler` line in the file.
    pub command_line: usize,
    /// The command's words after `ambler` (quotes removed, the trailing comment dropped).
    pub args: Vec<String>,
    /// The command as written, without the prompt.
    pub command: String,
    pub run: bool,
    /// The documented output, lines `command_line + 1 ..` up to the next command or fence.
    pub expected: Vec<String>,
}

impl Example {
    /// 1-based line of the command, for messages.
    pub fn line(&self) -> usize {
        self.command_line + 1
    }
    /// 0-based index one past the documented output.
    pub fn output_end(&self) -> usize {
        self.command_line + 1 + self.expected.len()
    }
}

/// Every example of `file`, in order.
pub fn examples(file: &Path, text: &str) -> Result<Vec<Example>, String> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        if !lines[i].starts_with("```") {
            i += 1;
            continue;
        }
        let start = i + 1;
        let mut end = start;
        while end < lines.len() && !lines[end].starts_with("```") {
            end += 1;
        }
        if end == lines.len() {
            return Err(format!("{}:{}: fenced block never closed", file.display(), i + 1));
        }
        if start < end && lines[start].starts_with("$ ambler") {
            out.extend(block_examples(file, &lines, start, end)?);
        }
        i = end + 1;
    }
    Ok(out)
}

fn block_examples(file: &Path, lines: &[&str], start: usize, end: usize) -> Result<Vec<Example>, String> {
    let mut out = Vec::new();
    let mut k = start;
    while k < end {
        let command = lines[k].strip_prefix(PROMPT).expect("a block's examples start at a prompt");
        let (words, comment) = split_command(command)
            .map_err(|e| format!("{}:{}: cannot read the command: {e}", file.display(), k + 1))?;
        if words.first().map(String::as_str) != Some("ambler") {
            return Err(format!(
                "{}:{}: a documented command must start with `ambler`",
                file.display(),
                k + 1
            ));
        }
        let mut next = k + 1;
        while next < end && !lines[next].starts_with(PROMPT) {
            next += 1;
        }
        out.push(Example {
            file: file.to_path_buf(),
            command_line: k,
            args: words[1..].to_vec(),
            command: command.to_string(),
            run: !comment.is_some_and(|c| c.trim_start().starts_with(NOT_RUN)),
            expected: lines[k + 1..next].iter().map(|l| l.to_string()).collect(),
        });
        k = next;
    }
    Ok(out)
}

/// Splits a command line into words as a POSIX shell would for the forms the documentation
/// uses (single and double quotes, backslash escapes), and returns the `# comment` after it.
pub fn split_command(line: &str) -> Result<(Vec<String>, Option<&str>), String> {
    let mut words = Vec::new();
    let mut word = String::new();
    let mut in_word = false;
    let mut chars = line.char_indices().peekable();
    while let Some((at, c)) = chars.next() {
        match c {
            '#' if !in_word => return Ok((words, Some(&line[at + 1..]))),
            ' ' | '\t' => {
                if in_word {
                    words.push(std::mem::take(&mut word));
                    in_word = false;
                }
            }
            '\'' => {
                in_word = true;
                loop {
                    match chars.next() {
                        Some((_, '\'')) => break,
                        Some((_, q)) => word.push(q),
                        None => return Err("unclosed single quote".into()),
                    }
                }
            }
            '"' => {
                in_word = true;
                loop {
                    match chars.next() {
                        Some((_, '"')) => break,
                        Some((_, '\\')) => match chars.next() {
                            Some((_, q)) => word.push(q),
                            None => return Err("backslash at the end".into()),
                        },
                        Some((_, q)) => word.push(q),
                        None => return Err("unclosed double quote".into()),
                    }
                }
            }
            '\\' => {
                in_word = true;
                match chars.next() {
                    Some((_, q)) => word.push(q),
                    None => return Err("backslash at the end".into()),
                }
            }
            '|' | '>' | '<' | '&' | ';' | '$' | '`' => {
                return Err(format!("`{c}` needs a shell; write the plain command"));
            }
            _ => {
                in_word = true;
                word.push(c);
            }
        }
    }
    if in_word {
        words.push(word);
    }
    Ok((words, None))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn commands_split_like_a_shell() {
        let (w, c) = split_command("ambler cycle x --set 'a=1 b' \"q\\\"\" # note").unwrap();
        assert_eq!(w, ["ambler", "cycle", "x", "--set", "a=1 b", "q\""]);
        assert_eq!(c, Some(" note"));
        assert!(split_command("ambler models | head").is_err());
    }

    #[test]
    fn blocks_give_one_example_per_command() {
        let text = "x\n```\n$ ambler models\na\n  ...\n$ ambler show simplest # not run: slow\n```\n```\nambler usage\n```\n";
        let ex = examples(Path::new("t.md"), text).unwrap();
        assert_eq!(ex.len(), 2);
        assert_eq!(ex[0].args, ["models"]);
        assert_eq!(ex[0].expected, ["a", "  ..."]);
        assert_eq!((ex[0].line(), ex[0].output_end()), (3, 5));
        assert!(ex[0].run && !ex[1].run);
        assert!(ex[1].expected.is_empty());
    }
}
