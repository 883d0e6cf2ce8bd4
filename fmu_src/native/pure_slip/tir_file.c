/*
 * The Magic Formula tyre property file (.tir) reader; see tir_file.h.
 *
 * Every step mirrors combined_slip/pure_slip/tir_file.py: the parser has the
 * same states and checks in the same order, so both give the same first
 * error for a broken file.
 */
#include "pure_slip/tir_file.h"

#include "pure_slip/tir_tire.h"

#include <sys/stat.h>

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define TIR_PI 3.14159265358979323846
#define TIR_A_MU 10.0 /* A_mu of the degressive friction scaling, (4.E8) */
#define SHOWN 40      /* characters of a value or key quoted in a message */
#define TEXT_SIZE 64  /* stored text of a value, NUL included */
#define WHAT_SIZE 512
#define MAX_FILE_SIZE (4L * 1024 * 1024) /* bytes; real .tir files are a few kB */
#define MAX_COEFFICIENT 1e15             /* in SI units, tir_file.py's MAX_COEFFICIENT */
#define MAX_CURVE_MAGNITUDE 1e15         /* N, N*m, N/rad, tir_parameters.py's */
#define CHECKED_LOADS 9                  /* loads from FZMIN to FZMAX at which the curves are checked */

#ifndef S_ISREG
#define S_ISREG(mode) (((mode)&S_IFMT) == S_IFREG)
#endif

#if defined(__GNUC__)
#define TIR_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define TIR_PRINTF(a, b)
#endif

/* ------------------------------------------------------------------ tables */

/* The tables keep one line per group of names. */
/* clang-format off */
enum { S_MODEL, S_DIMENSION, S_VERTICAL, S_SCALING, S_LONG, S_LAT, S_ALIGN, S_UNITS, S_FORCE_RANGE, N_SECTIONS };
static const char *const SECTION_NAMES[N_SECTIONS] = {
    "MODEL", "DIMENSION", "VERTICAL", "SCALING_COEFFICIENTS", "LONGITUDINAL_COEFFICIENTS",
    "LATERAL_COEFFICIENTS", "ALIGNING_COEFFICIENTS", "UNITS", "VERTICAL_FORCE_RANGE",
};

enum { REQUIRED, DEFAULT_ONE, DEFAULT_ZERO };

typedef struct {
    const char *name;
    int section;
    int kind;           /* REQUIRED, DEFAULT_ONE or DEFAULT_ZERO */
    int family;         /* 0: all, else TIR_MF52 / TIR_MF61 only */
    signed char dim[5]; /* exponents of LENGTH, FORCE, ANGLE, MASS, TIME */
    int positive;       /* must be > 0 */
    int nonzero;        /* must be != 0 */
} CoefficientInfo;

#define SCALE(name) {name, S_SCALING, DEFAULT_ONE, 0, {0, 0, 0, 0, 0}, 0, 0}
#define LONG(name) {name, S_LONG, REQUIRED, 0, {0, 0, 0, 0, 0}, 0, 0}
#define LAT(name) {name, S_LAT, REQUIRED, 0, {0, 0, 0, 0, 0}, 0, 0}
#define ALIGN(name) {name, S_ALIGN, REQUIRED, 0, {0, 0, 0, 0, 0}, 0, 0}

/* Same order as enum TirCoefficient and tir_file.py's COEFFICIENTS. */
static const CoefficientInfo COEFFICIENTS[TIR_N_COEFFICIENTS] = {
    {"LONGVL", S_MODEL, REQUIRED, 0, {1, 0, 0, 0, -1}, 1, 0},
    {"UNLOADED_RADIUS", S_DIMENSION, REQUIRED, 0, {1, 0, 0, 0, 0}, 1, 0},
    {"FNOMIN", S_VERTICAL, REQUIRED, 0, {0, 1, 0, 0, 0}, 1, 0},
    {"LFZO", S_SCALING, DEFAULT_ONE, 0, {0, 0, 0, 0, 0}, 1, 0},
    SCALE("LCX"), SCALE("LMUX"), SCALE("LEX"), SCALE("LKX"), SCALE("LHX"), SCALE("LVX"),
    SCALE("LCY"),
    {"LMUY", S_SCALING, DEFAULT_ONE, 0, {0, 0, 0, 0, 0}, 0, 1},
    SCALE("LEY"), SCALE("LKY"), SCALE("LHY"), SCALE("LVY"), SCALE("LTR"), SCALE("LRES"),
    LONG("PCX1"), LONG("PDX1"), LONG("PDX2"), LONG("PEX1"), LONG("PEX2"), LONG("PEX3"),
    LONG("PEX4"), LONG("PKX1"), LONG("PKX2"), LONG("PKX3"), LONG("PHX1"), LONG("PHX2"),
    LONG("PVX1"), LONG("PVX2"),
    LAT("PCY1"), LAT("PDY1"), LAT("PDY2"), LAT("PEY1"), LAT("PEY2"), LAT("PEY3"), LAT("PKY1"),
    {"PKY2", S_LAT, REQUIRED, 0, {0, 0, 0, 0, 0}, 0, 1},
    {"PKY4", S_LAT, REQUIRED, TIR_MF61, {0, 0, 0, 0, 0}, 0, 0},
    LAT("PHY1"), LAT("PHY2"), LAT("PVY1"), LAT("PVY2"),
    ALIGN("QBZ1"), ALIGN("QBZ2"), ALIGN("QBZ3"), ALIGN("QBZ9"),
    {"QBZ10", S_ALIGN, DEFAULT_ZERO, 0, {0, 0, 0, 0, 0}, 0, 0},
    ALIGN("QCZ1"), ALIGN("QDZ1"), ALIGN("QDZ2"), ALIGN("QDZ6"), ALIGN("QDZ7"), ALIGN("QEZ1"),
    ALIGN("QEZ2"), ALIGN("QEZ3"), ALIGN("QEZ4"), ALIGN("QHZ1"), ALIGN("QHZ2"),
};

typedef struct {
    const char *name;
    double size; /* in SI units */
} Unit;

static const Unit LENGTH_UNITS[] = {
    {"meter", 1.0}, {"meters", 1.0}, {"metre", 1.0}, {"metres", 1.0}, {"m", 1.0},
    {"millimeter", 1e-3}, {"millimeters", 1e-3}, {"millimetre", 1e-3}, {"millimetres", 1e-3}, {"mm", 1e-3},
    {"centimeter", 1e-2}, {"centimeters", 1e-2}, {"centimetre", 1e-2}, {"centimetres", 1e-2}, {"cm", 1e-2},
    {"kilometer", 1e3}, {"kilometers", 1e3}, {"kilometre", 1e3}, {"kilometres", 1e3}, {"km", 1e3},
    {"inch", 0.0254}, {"inches", 0.0254}, {"in", 0.0254},
    {"foot", 0.3048}, {"feet", 0.3048}, {"ft", 0.3048},
    {"mile", 1609.344}, {"miles", 1609.344}, {"mi", 1609.344},
    {NULL, 0.0},
};
static const Unit FORCE_UNITS[] = {
    {"newton", 1.0}, {"newtons", 1.0}, {"n", 1.0},
    {"kilonewton", 1e3}, {"kilonewtons", 1e3}, {"kn", 1e3},
    {"millinewton", 1e-3}, {"millinewtons", 1e-3}, {"mn", 1e-3},
    {"pound_force", 4.4482216152605}, {"pounds_force", 4.4482216152605}, {"lbf", 4.4482216152605},
    {"kpound_force", 4448.2216152605}, {"kip", 4448.2216152605}, {"kips", 4448.2216152605},
    {"kilogram_force", 9.80665}, {"kgf", 9.80665},
    {"ounce_force", 0.27801385095378125}, {"ozf", 0.27801385095378125},
    {"dyne", 1e-5}, {"dynes", 1e-5}, {"dyn", 1e-5},
    {NULL, 0.0},
};
static const Unit ANGLE_UNITS[] = {
    {"radian", 1.0}, {"radians", 1.0}, {"rad", 1.0},
    {"degree", TIR_PI / 180.0}, {"degrees", TIR_PI / 180.0}, {"deg", TIR_PI / 180.0},
    {NULL, 0.0},
};
static const Unit MASS_UNITS[] = {
    {"kilogram", 1.0}, {"kilograms", 1.0}, {"kg", 1.0},
    {"gram", 1e-3}, {"grams", 1e-3}, {"g", 1e-3},
    {"megagram", 1e3}, {"megagrams", 1e3}, {"tonne", 1e3}, {"tonnes", 1e3}, {"t", 1e3},
    {"pound_mass", 0.45359237}, {"pounds_mass", 0.45359237}, {"lbm", 0.45359237},
    {"kpound_mass", 453.59237},
    {"ounce_mass", 0.028349523125}, {"oz", 0.028349523125},
    {"slug", 14.593902937206364}, {"slugs", 14.593902937206364},
    {NULL, 0.0},
};
static const Unit TIME_UNITS[] = {
    {"second", 1.0}, {"seconds", 1.0}, {"sec", 1.0}, {"s", 1.0},
    {"millisecond", 1e-3}, {"milliseconds", 1e-3}, {"msec", 1e-3}, {"ms", 1e-3},
    {"minute", 60.0}, {"minutes", 60.0}, {"min", 60.0},
    {"hour", 3600.0}, {"hours", 3600.0}, {"hr", 3600.0}, {"h", 3600.0},
    {NULL, 0.0},
};
static const char *const UNIT_KINDS[5] = {"LENGTH", "FORCE", "ANGLE", "MASS", "TIME"};
static const Unit *const UNIT_TABLES[5] = {LENGTH_UNITS, FORCE_UNITS, ANGLE_UNITS, MASS_UNITS, TIME_UNITS};

typedef struct {
    int code;
    int family;
} Fittyp;
static const Fittyp FITTYPS[] = {
    {5, TIR_MF52}, {6, TIR_MF52}, {21, TIR_MF52}, {51, TIR_MF52}, {52, TIR_MF52},
    {61, TIR_MF61}, {62, TIR_MF61}, {0, 0},
};

typedef struct {
    const char *name;
    int family; /* 0: says nothing about the version */
} FileFormat;
static const FileFormat FILE_FORMATS[] = {
    {"PAC2002", TIR_MF52}, {"MF_05", TIR_MF52}, {"MF_52", TIR_MF52},
    {"MF_61", TIR_MF61}, {"MF_62", TIR_MF61}, {"USER", 0}, {NULL, 0},
};
/* clang-format on */

/* ------------------------------------------------------------- text spans */

typedef struct {
    const char *s;
    size_t n;
} Span;

static int is_ws(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

static char ascii_upper(char c) { return (c >= 'a' && c <= 'z') ? (char)(c - 'a' + 'A') : c; }

static char ascii_lower(char c) { return (c >= 'A' && c <= 'Z') ? (char)(c - 'A' + 'a') : c; }

static Span span(const char *s, size_t n)
{
    Span x;
    x.s = s;
    x.n = n;
    return x;
}

static Span strip(Span x)
{
    while (x.n > 0 && is_ws(x.s[0])) {
        x.s++;
        x.n--;
    }
    while (x.n > 0 && is_ws(x.s[x.n - 1])) {
        x.n--;
    }
    return x;
}

static size_t find(Span x, char c)
{
    size_t i;
    for (i = 0; i < x.n; i++) {
        if (x.s[i] == c) {
            return i;
        }
    }
    return x.n;
}

/* Index of the first '$' or '!', or x.n. */
static size_t comment_start(Span x)
{
    size_t i;
    for (i = 0; i < x.n; i++) {
        if (x.s[i] == '$' || x.s[i] == '!') {
            return i;
        }
    }
    return x.n;
}

/* Copy at most limit characters (and size - 1) of x into out. */
static void copy(Span x, size_t limit, char *out, size_t size)
{
    size_t n = x.n < limit ? x.n : limit;
    if (n > size - 1) {
        n = size - 1;
    }
    memcpy(out, x.s, n);
    out[n] = '\0';
}

/* Does x, upper-cased, equal name? */
static int equals_upper(Span x, const char *name)
{
    size_t i, n = strlen(name);
    if (x.n != n) {
        return 0;
    }
    for (i = 0; i < n; i++) {
        if (ascii_upper(x.s[i]) != name[i]) {
            return 0;
        }
    }
    return 1;
}

/* Does x, lower-cased, equal name? */
static int equals_lower(Span x, const char *name)
{
    size_t i, n = strlen(name);
    if (x.n != n) {
        return 0;
    }
    for (i = 0; i < n; i++) {
        if (ascii_lower(x.s[i]) != name[i]) {
            return 0;
        }
    }
    return 1;
}

/* Key shown in a parse error: the text before '=' (or the line), first word. */
static void first_token(Span line, char out[SHOWN + 1])
{
    Span head = strip(span(line.s, find(line, '=')));
    size_t i;
    for (i = 0; i < head.n; i++) {
        if (is_ws(head.s[i])) {
            break;
        }
    }
    head.n = i;
    if (head.n == 0) {
        strcpy(out, "=");
    } else {
        copy(head, SHOWN, out, SHOWN + 1);
    }
}

static int is_digit(char c) { return c >= '0' && c <= '9'; }

/* A number [+-](d+[.d*]|.d+)([eEdD][+-]d+), finite. The digits are handed to
 * strtod as an integer and a decimal exponent, so that the locale's decimal
 * point does not matter and the result is correctly rounded. */
static int parse_number(Span x, double *out)
{
    char buffer[TIR_MAX_LINE_LENGTH + 32];
    size_t i = 0, n = 0, digits = 0, fraction = 0;
    long exponent = 0;
    int negative_exponent = 0;
    double value;
    if (x.n == 0 || x.n > TIR_MAX_LINE_LENGTH) {
        return 0;
    }
    if (x.s[i] == '+' || x.s[i] == '-') {
        buffer[n++] = x.s[i++];
    }
    while (i < x.n && is_digit(x.s[i])) {
        buffer[n++] = x.s[i++];
        digits++;
    }
    if (i < x.n && x.s[i] == '.') {
        i++;
        while (i < x.n && is_digit(x.s[i])) {
            buffer[n++] = x.s[i++];
            digits++;
            fraction++;
        }
    }
    if (digits == 0) {
        return 0;
    }
    if (i < x.n && (x.s[i] == 'e' || x.s[i] == 'E' || x.s[i] == 'd' || x.s[i] == 'D')) {
        size_t exponent_digits = 0;
        i++;
        if (i < x.n && (x.s[i] == '+' || x.s[i] == '-')) {
            negative_exponent = x.s[i] == '-';
            i++;
        }
        while (i < x.n && is_digit(x.s[i])) {
            if (exponent < 100000000L) {
                exponent = exponent * 10 + (x.s[i] - '0');
            }
            i++;
            exponent_digits++;
        }
        if (exponent_digits == 0) {
            return 0;
        }
    }
    if (i != x.n) {
        return 0;
    }
    if (negative_exponent) {
        exponent = -exponent;
    }
    exponent -= (long)fraction;
    sprintf(buffer + n, "e%ld", exponent);
    value = strtod(buffer, NULL);
    if (!isfinite(value)) {
        return 0;
    }
    *out = value;
    return 1;
}

/* ----------------------------------------------------------------- parser */

enum { KIND_UNKNOWN, KIND_KEYS, KIND_TABLE };

/* ``text`` keeps the first characters of a value for messages; ``match`` the
 * value stripped, for comparison with unit and format names, unless it is
 * longer than it can hold (``long_match``), when it matches no name: Python
 * compares the whole stripped value. */
typedef struct {
    int present;
    int numeric;
    double value;
    long line;
    char text[TEXT_SIZE];
    char match[TEXT_SIZE];
    int long_match;
} Item;

typedef struct {
    const char *path;
    char *error;
    size_t error_size;
    long line;
    int in_section;
    int current; /* index into SECTION_NAMES, or -1 */
    char section[TEXT_SIZE];
    int kind;
    long content;
    long header_line;
    long section_line[N_SECTIONS]; /* header line of the first occurrence, 0 if absent */
    Item coef[TIR_N_COEFFICIENTS];
    Item units[5];
    Item fittyp;
    Item file_format;
    Item load_range[2]; /* FZMIN, FZMAX of [VERTICAL_FORCE_RANGE] */
} Parser;

static int fail(const Parser *p, long line, const char *key, const char *format, ...) TIR_PRINTF(4, 5);

static int fail(const Parser *p, long line, const char *key, const char *format, ...)
{
    char what[WHAT_SIZE];
    va_list args;
    va_start(args, format);
    vsnprintf(what, sizeof what, format, args);
    va_end(args);
    if (p->error != NULL && p->error_size > 0) {
        /* Without "line 0:" (the file as a whole) and "-:" (no key), as in tir_file.py. */
        char where[32] = "", named[WHAT_SIZE] = "";
        if (line != 0)
            snprintf(where, sizeof where, " line %ld:", line);
        if (strcmp(key, "-") != 0)
            snprintf(named, sizeof named, " %s:", key);
        snprintf(p->error, p->error_size, "%s:%s%s %s", p->path, where, named, what);
    }
    return 1;
}

static int missing_equals(const Parser *p, Span s)
{
    char token[SHOWN + 1], name[SHOWN + 1];
    first_token(s, token);
    copy(span(p->section, strlen(p->section)), SHOWN, name, sizeof name);
    return fail(p, p->line, token, "missing '=' in section [%s] (expected KEY = value)", name);
}

static int start_section(Parser *p, Span s)
{
    char token[SHOWN + 1], shown[SHOWN + 3];
    size_t end = find(s, ']'), i;
    Span name, rest;
    if (end == s.n) {
        first_token(s, token);
        return fail(p, p->line, token, "section header without closing ']'");
    }
    name = strip(span(s.s + 1, end - 1));
    if (name.n == 0) {
        first_token(s, token);
        return fail(p, p->line, token, "empty section name");
    }
    copy(name, TEXT_SIZE - 1, p->section, sizeof p->section);
    for (i = 0; p->section[i] != '\0'; i++) {
        p->section[i] = ascii_upper(p->section[i]);
    }
    rest = strip(span(s.s + end + 1, s.n - end - 1));
    if (rest.n > 0 && rest.s[0] != '$' && rest.s[0] != '!') {
        char upper[SHOWN + 1];
        copy(span(p->section, strlen(p->section)), SHOWN, upper, sizeof upper);
        sprintf(shown, "[%s]", upper);
        return fail(p, p->line, shown, "unexpected text after the section header");
    }
    p->in_section = 1;
    p->kind = KIND_UNKNOWN;
    p->content = 0;
    p->header_line = p->line;
    p->current = -1;
    for (i = 0; i < N_SECTIONS; i++) {
        if (equals_upper(name, SECTION_NAMES[i])) {
            p->current = (int)i;
            if (p->section_line[i] == 0) {
                p->section_line[i] = p->line;
            }
        }
    }
    return 0;
}

static void store(Item *item, long line, int numeric, double value, Span text)
{
    Span stripped = strip(text);
    item->present = 1;
    item->numeric = numeric;
    item->value = value;
    item->line = line;
    copy(text, TEXT_SIZE - 1, item->text, sizeof item->text);
    copy(stripped, TEXT_SIZE - 1, item->match, sizeof item->match);
    item->long_match = stripped.n > TEXT_SIZE - 1;
}

static int key_line(Parser *p, Span s, size_t eq)
{
    char token[SHOWN + 1], shown[SHOWN + 1], name[SHOWN + 1];
    Span key = strip(span(s.s, eq)), v, text;
    double value = 0.0;
    int numeric = 0;
    size_t i;
    for (i = 0; i < key.n; i++) {
        if (is_ws(key.s[i])) {
            break;
        }
    }
    if (key.n == 0 || i < key.n) {
        first_token(s, token);
        copy(key, SHOWN, shown, sizeof shown);
        return fail(p, p->line, token, "invalid key name '%s'", shown);
    }
    copy(key, SHOWN, shown, sizeof shown);
    if (p->kind == KIND_TABLE) {
        copy(span(p->section, strlen(p->section)), SHOWN, name, sizeof name);
        return fail(p, p->line, shown, "KEY = value line in table section [%s]", name);
    }
    p->kind = KIND_KEYS;
    p->content++;
    v = strip(span(s.s + eq + 1, s.n - eq - 1));
    if (v.n > 0 && (v.s[0] == '\'' || v.s[0] == '"')) {
        size_t close = find(span(v.s + 1, v.n - 1), v.s[0]) + 1;
        Span rest;
        if (close == v.n) {
            return fail(p, p->line, shown, "unterminated quoted string");
        }
        rest = strip(span(v.s + close + 1, v.n - close - 1));
        if (rest.n > 0 && rest.s[0] != '$' && rest.s[0] != '!') {
            return fail(p, p->line, shown, "unexpected text after the quoted value");
        }
        text = span(v.s + 1, close - 1);
    } else {
        text = strip(span(v.s, comment_start(v)));
        if (text.n == 0) {
            return fail(p, p->line, shown, "missing value");
        }
        numeric = parse_number(text, &value);
        if (!numeric && (is_digit(text.s[0]) || text.s[0] == '+' || text.s[0] == '-' || text.s[0] == '.')) {
            char bad[SHOWN + 1];
            copy(text, SHOWN, bad, sizeof bad);
            return fail(p, p->line, shown, "value '%s' is not a number", bad);
        }
    }
    if (p->current < 0) {
        return 0;
    }
    for (i = 0; i < TIR_N_COEFFICIENTS; i++) {
        if (COEFFICIENTS[i].section == p->current && equals_upper(key, COEFFICIENTS[i].name)) {
            store(&p->coef[i], p->line, numeric, value, text);
        }
    }
    if (p->current == S_UNITS) {
        for (i = 0; i < 5; i++) {
            if (equals_upper(key, UNIT_KINDS[i])) {
                store(&p->units[i], p->line, numeric, value, text);
            }
        }
    }
    if (p->current == S_FORCE_RANGE) {
        if (equals_upper(key, "FZMIN")) {
            store(&p->load_range[0], p->line, numeric, value, text);
        }
        if (equals_upper(key, "FZMAX")) {
            store(&p->load_range[1], p->line, numeric, value, text);
        }
    }
    if (p->current == S_MODEL) {
        if (equals_upper(key, "FITTYP")) {
            store(&p->fittyp, p->line, numeric, value, text);
        }
        if (equals_upper(key, "PROPERTY_FILE_FORMAT")) {
            store(&p->file_format, p->line, numeric, value, text);
        }
    }
    return 0;
}

static int table_row(Parser *p, Span s)
{
    Span row = span(s.s, comment_start(s));
    size_t i = 0, tokens = 0;
    while (i < row.n) {
        size_t start;
        double value;
        while (i < row.n && (is_ws(row.s[i]) || row.s[i] == ',')) {
            i++;
        }
        if (i == row.n) {
            break;
        }
        start = i;
        while (i < row.n && !is_ws(row.s[i]) && row.s[i] != ',') {
            i++;
        }
        if (!parse_number(span(row.s + start, i - start), &value)) {
            return missing_equals(p, s);
        }
        tokens++;
    }
    if (p->kind == KIND_KEYS || tokens == 0) {
        return missing_equals(p, s);
    }
    p->kind = KIND_TABLE;
    p->content++;
    return 0;
}

static int parse_line(Parser *p, Span s)
{
    char token[SHOWN + 1];
    size_t comment, eq;
    if (s.n == 0 || s.s[0] == '$' || s.s[0] == '!') {
        return 0;
    }
    if (s.s[0] == '[') {
        return start_section(p, s);
    }
    if (!p->in_section) {
        first_token(s, token);
        return fail(p, p->line, token, "text before the first [SECTION] header");
    }
    comment = comment_start(s);
    eq = find(s, '=');
    if (eq < s.n && eq < comment) {
        return key_line(p, s, eq);
    }
    if (s.s[0] == '{') {
        if (p->kind == KIND_KEYS) {
            return missing_equals(p, s);
        }
        p->kind = KIND_TABLE;
        p->content++;
        return 0;
    }
    return table_row(p, s);
}

/* ------------------------------------------------------- after the parse */

static double unit_size(const Unit *table, Span name)
{
    for (; table->name != NULL; table++) {
        if (equals_lower(name, table->name)) {
            return table->size;
        }
    }
    return 0.0;
}

static int fittyp_family(double code)
{
    const Fittyp *f;
    if (!(fabs(code) < 1e6) || code != floor(code)) {
        return 0;
    }
    for (f = FITTYPS; f->code != 0; f++) {
        if ((double)f->code == code) {
            return f->family;
        }
    }
    return 0;
}

static const char *family_name(int family) { return family == TIR_MF61 ? "MF 6.1" : "MF 5.2"; }

static void add_warning(TirModel *model, const Parser *p, long line, const char *key, const char *what)
{
    size_t used = strlen(model->warning);
    if (used > 0 && used + 1 < sizeof model->warning) {
        model->warning[used++] = '\n';
        model->warning[used] = '\0';
    }
    if (used + 1 < sizeof model->warning) {
        snprintf(model->warning + used, sizeof model->warning - used, "%s: line %ld: %s: %s", p->path, line,
                 key, what);
    }
}

static int check(Parser *p, TirModel *model, long line_count)
{
    double sizes[5];
    char shown[SHOWN + 1], what[WHAT_SIZE];
    int family = 0, fittyp_unknown = 0, format_unknown = 0;
    size_t i, k;

    /* [UNITS] */
    for (k = 0; k < 5; k++) {
        const Item *unit = &p->units[k];
        sizes[k] = 1.0;
        if (unit->present) {
            sizes[k] =
                unit->long_match ? 0.0 : unit_size(UNIT_TABLES[k], span(unit->match, strlen(unit->match)));
            if (sizes[k] == 0.0) {
                copy(span(unit->text, strlen(unit->text)), SHOWN, shown, sizeof shown);
                return fail(p, unit->line, UNIT_KINDS[k], "unknown unit '%s'", shown);
            }
        }
    }

    /* Family from FITTYP, PROPERTY_FILE_FORMAT or the presence of PKY4. */
    if (p->fittyp.present) {
        if (!p->fittyp.numeric) {
            copy(span(p->fittyp.text, strlen(p->fittyp.text)), SHOWN, shown, sizeof shown);
            return fail(p, p->fittyp.line, "FITTYP", "value '%s' is not a number", shown);
        }
        family = fittyp_family(p->fittyp.value);
        fittyp_unknown = family == 0;
    }
    if (p->file_format.present) {
        Span name = span(p->file_format.match, strlen(p->file_format.match));
        const FileFormat *f;
        format_unknown = 1;
        for (f = FILE_FORMATS; f->name != NULL; f++) {
            if (!p->file_format.long_match && equals_upper(name, f->name)) {
                format_unknown = 0;
                if (family == 0) {
                    family = f->family;
                }
            }
        }
    }
    if (family == 0) {
        family = p->coef[TIR_PKY4].present ? TIR_MF61 : TIR_MF52;
    }
    model->family = family;
    if (fittyp_unknown) {
        copy(span(p->fittyp.text, strlen(p->fittyp.text)), SHOWN, shown, sizeof shown);
        snprintf(what, sizeof what, "unknown value '%s'; loading as %s", shown, family_name(family));
        add_warning(model, p, p->fittyp.line, "FITTYP", what);
    }
    if (format_unknown) {
        copy(span(p->file_format.text, strlen(p->file_format.text)), SHOWN, shown, sizeof shown);
        snprintf(what, sizeof what, "unknown value '%s'; loading as %s", shown, family_name(family));
        add_warning(model, p, p->file_format.line, "PROPERTY_FILE_FORMAT", what);
    }
    if (!p->fittyp.present && !p->file_format.present) {
        snprintf(what, sizeof what, "no FITTYP or PROPERTY_FILE_FORMAT; loading as %s", family_name(family));
        add_warning(model, p, p->section_line[S_MODEL], "FITTYP", what);
    }

    /* The coefficients, in table order. */
    for (i = 0; i < TIR_N_COEFFICIENTS; i++) {
        const CoefficientInfo *info = &COEFFICIENTS[i];
        const Item *item = &p->coef[i];
        double value, scale;
        if (info->family != 0 && info->family != family) {
            model->coef[i] = 0.0;
            continue;
        }
        if (!item->present) {
            model->coef[i] = info->kind == DEFAULT_ONE ? 1.0 : 0.0;
            if (info->kind != REQUIRED) {
                continue;
            }
            if (p->section_line[info->section] == 0) {
                char section[TEXT_SIZE + 2];
                sprintf(section, "[%s]", SECTION_NAMES[info->section]);
                return fail(p, line_count, section, "missing required section (truncated file?)");
            }
            return fail(p, p->section_line[info->section], info->name,
                        "missing required coefficient in section [%s]", SECTION_NAMES[info->section]);
        }
        copy(span(item->text, strlen(item->text)), SHOWN, shown, sizeof shown);
        if (!item->numeric) {
            return fail(p, item->line, info->name, "value '%s' is not a number", shown);
        }
        value = item->value;
        if (info->dim[0] != 0 || info->dim[1] != 0 || info->dim[2] != 0 || info->dim[3] != 0
            || info->dim[4] != 0) {
            scale = pow(sizes[0], info->dim[0]) * pow(sizes[1], info->dim[1]) * pow(sizes[2], info->dim[2])
                    * pow(sizes[3], info->dim[3]) * pow(sizes[4], info->dim[4]);
            value = value * scale;
        }
        if (info->positive && !(value > 0.0)) {
            return fail(p, item->line, info->name, "must be > 0, got '%s'", shown);
        }
        if (info->nonzero && value == 0.0) {
            return fail(p, item->line, info->name, "must be nonzero, got '%s'", shown);
        }
        if (!(fabs(value) <= MAX_COEFFICIENT)) {
            return fail(p, item->line, info->name, "must be at most %g in magnitude, got '%s'",
                        MAX_COEFFICIENT, shown);
        }
        model->coef[i] = value;
    }

    /* FZMIN, FZMAX: loads as given (a force), 0 where absent or not a number. */
    for (k = 0; k < 2; k++) {
        const Item *item = &p->load_range[k];
        model->load_range[k] = item->present && item->numeric ? item->value * sizes[1] : 0.0;
    }
    return 0;
}

/* tir_parameters.py's curve_problem: 1 if the curves with their shifts, their stiffnesses, peaks and
 * offsets exceed MAX_CURVE_MAGNITUDE (or are not finite) at the checked loads and slips. */
static int curves_overflow(const TirModel *loaded)
{
    static const double slips[] = {-1.0, -0.5, -0.1, 0.0, 0.1, 0.5, 1.0};
    const size_t n_slips = sizeof slips / sizeof slips[0];
    TirModel model = *loaded;
    double low, high, values[8 + 3 * sizeof slips / sizeof slips[0]];
    size_t k, i, n;

    model.shifts = 1;
    tir_load_range(&model, &low, &high);
    for (k = 0; k < CHECKED_LOADS; k++) {
        const double load = low + (high - low) * (double)k / (CHECKED_LOADS - 1);
        tir_stiffness(&model, load, &values[0], &values[1], &values[2]);
        tir_peaks(&model, load, &values[3], &values[4]);
        tir_offsets(&model, load, &values[5], &values[6], &values[7]);
        n = 8;
        for (i = 0; i < n_slips; i++) {
            values[n++] = tir_fx0(&model, slips[i], load);
        }
        for (i = 0; i < n_slips; i++) {
            values[n++] = tir_fy0(&model, 0.5 * TIR_PI * slips[i], load);
        }
        for (i = 0; i < n_slips; i++) {
            values[n++] = tir_mz0(&model, 0.5 * TIR_PI * slips[i], load);
        }
        for (i = 0; i < n; i++) {
            if (!(fabs(values[i]) <= MAX_CURVE_MAGNITUDE)) {
                return 1;
            }
        }
    }
    return 0;
}

int tir_load(const char *path, int shifts, TirModel *model, char *error, size_t error_size)
{
    Parser p;
    FILE *file;
    char line[TIR_MAX_LINE_LENGTH + 2];
    const double *c;
    int status = 0;
    long bytes_read = 0;

    memset(&p, 0, sizeof p);
    p.path = path != NULL ? path : "";
    p.error = error;
    p.error_size = error_size;
    p.current = -1;
    if (error != NULL && error_size > 0) {
        error[0] = '\0';
    }
    if (model == NULL) {
        return fail(&p, 0, "-", "no model to load into");
    }
    memset(model, 0, sizeof *model);
    if (path == NULL) {
        return fail(&p, 0, "-", "cannot open file (%s)", strerror(ENOENT));
    }
    { /* before opening: a FIFO would block the open, /dev/zero never end */
        struct stat info;
        if (stat(path, &info) != 0) {
            return fail(&p, 0, "-", "cannot open file (%s)", strerror(errno));
        }
        if (!S_ISREG(info.st_mode)) {
            return fail(&p, 0, "-", "not a regular file");
        }
        if (info.st_size > MAX_FILE_SIZE) {
            return fail(&p, 0, "-", "file larger than %ld bytes", MAX_FILE_SIZE);
        }
    }
    file = fopen(path, "rb");
    if (file == NULL) {
        return fail(&p, 0, "-", "cannot open file (%s)", strerror(errno));
    }
    for (;;) {
        size_t stored = 0, total = 0;
        int ch, last = -1, got = 0, nul = 0;
        Span text;
        while ((ch = getc(file)) != EOF) {
            got = 1;
            if (++bytes_read > MAX_FILE_SIZE) { /* a file larger than it said (/proc) */
                break;
            }
            if (ch == '\n') {
                break;
            }
            nul |= ch == '\0';
            if (stored < sizeof line - 1) {
                line[stored++] = (char)ch;
            }
            total++;
            last = ch;
        }
        if (!got) {
            break;
        }
        if (bytes_read > MAX_FILE_SIZE) {
            status = fail(&p, 0, "-", "file larger than %ld bytes", MAX_FILE_SIZE);
            break;
        }
        p.line++;
        if (last == '\r') {
            total--;
            if (stored > total) {
                stored = total;
            }
        }
        if (p.line == 1 && stored >= 3 && (unsigned char)line[0] == 0xEF && (unsigned char)line[1] == 0xBB
            && (unsigned char)line[2] == 0xBF) {
            memmove(line, line + 3, stored - 3);
            stored -= 3;
            total -= 3;
        }
        line[stored] = '\0';
        text = strip(span(line, stored));
        if (total > TIR_MAX_LINE_LENGTH) {
            char token[SHOWN + 1];
            first_token(text, token);
            status = fail(&p, p.line, token, "line longer than %d characters", TIR_MAX_LINE_LENGTH);
            break;
        }
        if (nul) { /* C strings end there: refused rather than read differently */
            status = fail(&p, p.line, "-", "line contains a NUL byte");
            break;
        }
        status = parse_line(&p, text);
        if (status != 0) {
            break;
        }
    }
    if (status == 0 && ferror(file)) {
        status = fail(&p, 0, "-", "cannot open file (%s)", strerror(errno));
    }
    fclose(file);
    if (status == 0 && p.in_section && p.content == 0) {
        char name[SHOWN + 3], upper[SHOWN + 1];
        copy(span(p.section, strlen(p.section)), SHOWN, upper, sizeof upper);
        sprintf(name, "[%s]", upper);
        status = fail(&p, p.header_line, name, "section header with nothing after it (truncated file?)");
    }
    if (status == 0) {
        status = check(&p, model, p.line);
    }
    if (status != 0) {
        memset(model, 0, sizeof *model);
        return status;
    }
    c = model->coef;
    model->shifts = shifts != 0;
    model->fz0 = c[TIR_FNOMIN] * c[TIR_LFZO];
    if (model->family == TIR_MF52) {
        model->ky_power = 2.0;
        model->lmux_v = c[TIR_LMUX];
        model->lmuy_v = c[TIR_LMUY];
    } else {
        model->ky_power = c[TIR_PKY4];
        model->lmux_v = TIR_A_MU * c[TIR_LMUX] / (1.0 + (TIR_A_MU - 1.0) * c[TIR_LMUX]);
        model->lmuy_v = TIR_A_MU * c[TIR_LMUY] / (1.0 + (TIR_A_MU - 1.0) * c[TIR_LMUY]);
    }
    if (curves_overflow(model)) {
        memset(model, 0, sizeof *model);
        return fail(
            &p, 0, "-",
            "coefficients too large: the Magic Formula curves exceed %g (or are not finite) within the "
            "file's load and slip ranges",
            MAX_CURVE_MAGNITUDE);
    }
    return 0;
}
