/* vp_json_out.c: see vp_json_out.h */
#include "vp_json_out.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

char *vp_json_format_number(char *buf, double v)
{
    if (!isfinite(v)) {
        strcpy(buf, "null");
        return buf;
    }
    if (v == 0.0) {
        v = 0.0; /* no "-0" */
    }
    snprintf(buf, VP_JSON_NUM_MAX, "%.9g", v);
    /* Whatever LC_NUMERIC says, the output is JSON: a decimal point that is not '.' (',' or a multi-byte
     * one) becomes '.', and anything else that is not part of a number is dropped. */
    {
        char *w = buf;
        bool point = false;
        for (const char *r = buf; *r != '\0'; r++) {
            char ch = *r;
            if ((ch >= '0' && ch <= '9') || ch == '-' || ch == '+' || ch == 'e' || ch == 'E') {
                *w++ = ch;
            } else if (!point) {
                *w++ = '.';
                point = true;
                /* skip the rest of a multi-byte decimal point */
                while (r[1] != '\0' && !((r[1] >= '0' && r[1] <= '9') || r[1] == 'e' || r[1] == 'E')) {
                    r++;
                }
            }
        }
        *w = '\0';
    }
    return buf;
}

void vp_json_number(FILE *f, double v)
{
    char buf[VP_JSON_NUM_MAX];
    fputs(vp_json_format_number(buf, v), f);
}

size_t vp_utf8_seq(const char *s, size_t n)
{
    const unsigned char *u = (const unsigned char *)s;
    size_t len, i;
    uint32_t cp, min;
    if (n == 0) {
        return 0;
    }
    if (u[0] < 0x80) {
        return 1;
    }
    if (u[0] >= 0xC2 && u[0] <= 0xDF) {
        len = 2;
        cp = u[0] & 0x1Fu;
        min = 0x80;
    } else if (u[0] >= 0xE0 && u[0] <= 0xEF) {
        len = 3;
        cp = u[0] & 0x0Fu;
        min = 0x800;
    } else if (u[0] >= 0xF0 && u[0] <= 0xF4) {
        len = 4;
        cp = u[0] & 0x07u;
        min = 0x10000;
    } else {
        return 0; /* a continuation byte, an overlong lead (C0, C1) or beyond U+10FFFF (F5..FF) */
    }
    if (n < len) {
        return 0;
    }
    for (i = 1; i < len; i++) {
        if ((u[i] & 0xC0u) != 0x80u) {
            return 0;
        }
        cp = (cp << 6) | (u[i] & 0x3Fu);
    }
    if (cp < min || cp > 0x10FFFFu || (cp >= 0xD800u && cp <= 0xDFFFu)) {
        return 0; /* overlong, too large, or a UTF-16 surrogate */
    }
    return len;
}

void vp_json_string(FILE *f, const char *s)
{
    size_t n;
    if (s == NULL) {
        fputs("null", f);
        return;
    }
    n = strlen(s);
    fputc('"', f);
    for (size_t i = 0; i < n;) {
        unsigned char ch = (unsigned char)s[i];
        size_t k;
        switch (ch) {
        case '"': fputs("\\\"", f); i++; continue;
        case '\\': fputs("\\\\", f); i++; continue;
        case '\n': fputs("\\n", f); i++; continue;
        case '\r': fputs("\\r", f); i++; continue;
        case '\t': fputs("\\t", f); i++; continue;
        default: break;
        }
        if (ch < 0x20 || ch == 0x7f) {
            fprintf(f, "\\u%04x", (unsigned)ch);
            i++;
            continue;
        }
        k = vp_utf8_seq(s + i, n - i);
        if (k == 0) {
            fputs("\\ufffd", f); /* a byte that is not part of valid UTF-8: the replacement character */
            i++;
            continue;
        }
        fwrite(s + i, 1, k, f);
        i += k;
    }
    fputc('"', f);
}

void vp_json_point(FILE *f, vp_vec2_t p)
{
    fputc('[', f);
    vp_json_number(f, (double)p.x);
    fputc(',', f);
    vp_json_number(f, (double)p.y);
    fputc(']', f);
}

const char *vp_path_kind_name(vp_path_kind_t kind)
{
    switch (kind) {
    case VP_PATH_SHORTEST:
        return "shortest";
    case VP_PATH_SHORTCUT:
        return "shortcut";
    case VP_PATH_ROADMAP:
        return "roadmap";
    }
    return "unknown";
}

bool vp_path_kind_parse(const char *name, vp_path_kind_t *kind)
{
    static const vp_path_kind_t kinds[] = {VP_PATH_SHORTEST, VP_PATH_SHORTCUT, VP_PATH_ROADMAP};
    size_t i;
    for (i = 0; i < sizeof kinds / sizeof kinds[0]; i++) {
        if (strcmp(name, vp_path_kind_name(kinds[i])) == 0) {
            *kind = kinds[i];
            return true;
        }
    }
    return false;
}
