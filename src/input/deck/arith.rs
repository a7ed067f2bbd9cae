//! Integer and float arithmetic of the deck language with Python's semantics where esys-rs can
//! follow them: floor division and modulo round toward negative infinity, shifts of any count,
//! and division by zero is an error. Python's integers are unbounded; esys-rs's are 64-bit, so a
//! result that would not fit is an `OverflowError` naming that limit, never a silent wrap (or, in
//! a debug build, a panic).

use super::value::Value;

/// The message of every integer overflow.
fn overflow(op: &str) -> String {
    format!("OverflowError: integer overflow in '{op}': esys-rs integers are 64-bit (Python's are unbounded); use a float for values beyond ±9.2e18")
}

/// `x op y` on two integers; `None` for an operator integers do not have.
pub fn int_binop(op: &str, x: i64, y: i64) -> Option<Result<Value, String>> {
    let of = || overflow(op);
    let r = match op {
        "+" => x.checked_add(y).map(Value::Int).ok_or_else(of),
        "-" => x.checked_sub(y).map(Value::Int).ok_or_else(of),
        "*" => x.checked_mul(y).map(Value::Int).ok_or_else(of),
        "/" if y == 0 => Err("ZeroDivisionError: division by zero".into()),
        "/" => Ok(Value::Float(x as f64 / y as f64)),
        "//" => floor_div(x, y).map(Value::Int),
        "%" => floor_mod(x, y).map(Value::Int),
        "**" => int_pow(x, y),
        "&" => Ok(Value::Int(x & y)),
        "|" => Ok(Value::Int(x | y)),
        "^" => Ok(Value::Int(x ^ y)),
        "<<" => shift_left(x, y),
        ">>" => shift_right(x, y),
        _ => return None,
    };
    Some(r)
}

/// Python's `//`: the floor of the exact quotient (`-7 // 2` is -4).
fn floor_div(x: i64, y: i64) -> Result<i64, String> {
    if y == 0 {
        return Err("ZeroDivisionError: integer division or modulo by zero".into());
    }
    // i64::MIN // -1 is the one quotient that does not fit
    let q = x.checked_div(y).ok_or_else(|| overflow("//"))?;
    Ok(if x % y != 0 && ((x < 0) != (y < 0)) {
        q - 1
    } else {
        q
    })
}

/// Python's `%`: the remainder takes the sign of the divisor (`-7 % 2` is 1).
fn floor_mod(x: i64, y: i64) -> Result<i64, String> {
    if y == 0 {
        return Err("ZeroDivisionError: integer division or modulo by zero".into());
    }
    // checked_rem: i64::MIN % -1 overflows in the machine instruction; the answer is 0
    let r = x.checked_rem(y).unwrap_or(0);
    Ok(if r != 0 && ((r < 0) != (y < 0)) {
        r + y
    } else {
        r
    })
}

/// `x ** y`: an integer for y >= 0 (as Python), a float for y < 0.
fn int_pow(x: i64, y: i64) -> Result<Value, String> {
    if y < 0 {
        if x == 0 {
            return Err("ZeroDivisionError: 0 cannot be raised to a negative power".into());
        }
        return Ok(Value::Float((x as f64).powf(y as f64)));
    }
    match x {
        0 => Ok(Value::Int((y == 0) as i64)),
        1 => Ok(Value::Int(1)),
        -1 => Ok(Value::Int(if y % 2 == 0 { 1 } else { -1 })),
        _ => u32::try_from(y)
            .ok()
            .and_then(|e| x.checked_pow(e))
            .map(Value::Int)
            .ok_or_else(|| overflow("**")),
    }
}

fn shift_left(x: i64, y: i64) -> Result<Value, String> {
    if y < 0 {
        return Err("ValueError: negative shift count".into());
    }
    if x == 0 {
        return Ok(Value::Int(0));
    }
    // the shift fits when shifting back restores x
    match u32::try_from(y).ok().filter(|&s| s < 64) {
        Some(s) if (x << s) >> s == x => Ok(Value::Int(x << s)),
        _ => Err(overflow("<<")),
    }
}

fn shift_right(x: i64, y: i64) -> Result<Value, String> {
    if y < 0 {
        return Err("ValueError: negative shift count".into());
    }
    // beyond 63 bits only the sign is left (Python: -5 >> 100 is -1)
    Ok(Value::Int(if y >= 64 { x >> 63 } else { x >> y }))
}

/// `x op y` on floats (or a float and an int); `None` for an operator floats do not have.
pub fn float_binop(op: &str, x: f64, y: f64) -> Option<Result<Value, String>> {
    let zero = |what: &str| Err(format!("ZeroDivisionError: float {what} by zero"));
    let r = match op {
        "+" => Ok(Value::Float(x + y)),
        "-" => Ok(Value::Float(x - y)),
        "*" => Ok(Value::Float(x * y)),
        "/" if y == 0.0 => zero("division"),
        "/" => Ok(Value::Float(x / y)),
        "//" if y == 0.0 => zero("floor division"),
        "//" => Ok(Value::Float((x / y).floor())),
        "%" if y == 0.0 => zero("modulo"),
        "%" => Ok(Value::Float(x - y * (x / y).floor())),
        "**" if x == 0.0 && y < 0.0 => {
            Err("ZeroDivisionError: 0.0 cannot be raised to a negative power".into())
        }
        "**" => Ok(Value::Float(x.powf(y))),
        _ => return None,
    };
    Some(r)
}

/// `int(x)` of a float: truncation, with CPython's errors for NaN and infinity, and an overflow
/// error where CPython would return a big integer.
pub fn float_to_int(x: f64) -> Result<i64, String> {
    if x.is_nan() {
        return Err("ValueError: cannot convert float NaN to integer".into());
    }
    if x.is_infinite() {
        return Err("OverflowError: cannot convert float infinity to integer".into());
    }
    let t = x.trunc();
    // -2^63 is representable, 2^63 is not
    const TWO_63: f64 = 9_223_372_036_854_775_808.0;
    if !(-TWO_63..TWO_63).contains(&t) {
        return Err(format!("OverflowError: {} does not fit in an integer: esys-rs integers are 64-bit (Python's are unbounded)", super::interp::py_float(x)));
    }
    Ok(t as i64)
}

/// `-x` of an integer.
pub fn int_neg(x: i64) -> Result<i64, String> {
    x.checked_neg().ok_or_else(|| overflow("-"))
}

/// `abs(x)` of an integer.
pub fn int_abs(x: i64) -> Result<i64, String> {
    x.checked_abs().ok_or_else(|| overflow("abs"))
}
