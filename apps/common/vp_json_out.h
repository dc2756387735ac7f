/*
 * vp_json_out.h — write JSON values to a stream: numbers with 9 significant digits ("%.9g"), the same
 * in every locale ('.' as decimal point, no grouping), strings escaped and always valid UTF-8. Host code.
 */
#ifndef VP_JSON_OUT_H
#define VP_JSON_OUT_H

#include <stdio.h>
#include "voroplan/voroplan.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Format v as a JSON number into buf (at least VP_JSON_NUM_MAX bytes): "%.9g" with the decimal point
 * forced to '.', "null" when v is not finite (JSON has no NaN / Infinity). Returns buf. */
#define VP_JSON_NUM_MAX 32
char *vp_json_format_number(char *buf, double v);

/* Write a number (as above), a string (quoted; '"', '\\' and control characters escaped; NULL writes
 * null), a point [x, y]. The string is written as valid UTF-8 JSON whatever the bytes: each byte that
 * is not part of a well-formed UTF-8 sequence (RFC 3629: no overlong forms, no surrogates, at most
 * U+10FFFF) is written as \ufffd, the replacement character. Scenario strings are UTF-8 already
 * (vp_scenario rejects others); file names from a command line and messages quoting them may not be. */
void vp_json_number(FILE *f, double v);
void vp_json_string(FILE *f, const char *s);
void vp_json_point(FILE *f, vp_vec2_t p);

/* Length of the well-formed UTF-8 sequence at s (n bytes available, n may be 0): 1..4, or 0 when the
 * bytes there are not one (a stray continuation byte, an overlong form, a surrogate, beyond U+10FFFF,
 * or cut short by n). */
size_t vp_utf8_seq(const char *s, size_t n);

/* The name of a path kind as the programs write it in JSON and take it on their command lines
 * ("shortest", "shortcut", "roadmap"), and back: vp_path_kind_parse returns false (and leaves *kind)
 * for any other name. One mapping for vp_plan, vp_sim and vp_daemon. */
#define VP_PATH_KIND_NAMES "shortest, shortcut or roadmap"
const char *vp_path_kind_name(vp_path_kind_t kind);
bool vp_path_kind_parse(const char *name, vp_path_kind_t *kind);

#ifdef __cplusplus
}
#endif

#endif /* VP_JSON_OUT_H */
