//! Line-level delta debugging: the smallest set of lines (to a local minimum) for which a test
//! still holds, so a crash's reproducer shows only what matters.

/// Remove chunks of lines from `data` while `still` holds, halving the chunk size down to one
/// line; at most `max_tries` calls of `still`.
pub fn lines(data: &[u8], mut still: impl FnMut(&[u8]) -> bool, max_tries: usize) -> Vec<u8> {
    let mut cur: Vec<Vec<u8>> = split_lines(data);
    let mut chunk = cur.len().div_ceil(2).max(1);
    let mut tries = 0;
    while tries < max_tries {
        let mut removed = false;
        let mut start = 0;
        while start < cur.len() && tries < max_tries {
            let end = (start + chunk).min(cur.len());
            let candidate: Vec<u8> = cur[..start]
                .iter()
                .chain(&cur[end..])
                .flatten()
                .copied()
                .collect();
            tries += 1;
            if still(&candidate) {
                cur.drain(start..end);
                removed = true;
            } else {
                start = end;
            }
        }
        if chunk == 1 && !removed {
            break;
        }
        chunk = (chunk / 2).max(1);
    }
    cur.concat()
}

/// `data`'s lines, each with its newline.
fn split_lines(data: &[u8]) -> Vec<Vec<u8>> {
    data.split_inclusive(|&b| b == b'\n')
        .map(<[u8]>::to_vec)
        .collect()
}
