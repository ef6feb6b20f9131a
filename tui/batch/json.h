/* json.h — JSON text for the batch outputs (batch_write.c, the field
 * check's report). */
#ifndef TT_JSON_H
#define TT_JSON_H

#include <stdio.h>

/* s as a JSON string, quotes included: '"' and '\\' escaped, \n \t \r
 * by name, every other control character as \u00XX; NULL as "". UTF-8
 * passes through. */
void json_string(FILE *f, const char *s);

#endif
