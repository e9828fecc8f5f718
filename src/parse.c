/* parse.c — running the scanner and parser over one source file. */
#include <stdio.h>
#include <stdlib.h>
#include "diag.h"
#include "parse.h"
#include "grammar/parser.h"

/* From the flex scanner (prefix pn_yy). */
typedef struct yy_buffer_state *YY_BUFFER_STATE;
int pn_yylex_init_extra(pn_lexctx *extra, yyscan_t *scanner);
int pn_yylex_destroy(yyscan_t scanner);
YY_BUFFER_STATE pn_yy_scan_bytes(const char *bytes, int len, yyscan_t scanner);

pn_ast *pn_parse_source(const pn_source *src) {
  pn_lexctx ctx = {0};
  yyscan_t scanner;
  ctx.src = src;
  if (pn_yylex_init_extra(&ctx, &scanner) != 0) { perror("penumbra"); exit(3); }
  pn_yy_scan_bytes(src->text, (int)src->len, scanner);
  int errors_before = pn_diag_errors();
  int rc = pn_yyparse(scanner, &ctx);
  pn_yylex_destroy(scanner);
  free(ctx.braces);
  if (rc != 0 || pn_diag_errors() > errors_before) return NULL;
  return ctx.root;
}
