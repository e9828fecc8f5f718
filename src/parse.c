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
pn_lexctx *pn_yyget_extra(yyscan_t scanner);
int pn_scan_token(PN_YYSTYPE *lval, PN_YYLTYPE *lloc, yyscan_t scanner);

/* ---- the one token rewrite
 *
 * POV-Ray's include files open a block inside a conditional:
 *     #if (C) merge { #else union { #end  …  }
 * which no grammar of nested blocks can read. The token stream is rewritten to
 *     #if (C) merge #else union #end {  …  }
 * (a block whose keyword an #if chooses, PN_AST_CONDBLOCK), dropping the second '{'. Nothing
 * is evaluated here: the rewrite looks at tokens only. */

#define QUEUE_MAX 512

typedef struct qtok {
  int tok;
  PN_YYSTYPE val;
  PN_YYLTYPE loc;
} qtok;

struct pn_tokq {
  qtok t[QUEUE_MAX];
  int head, n;   /* tokens t[head .. head+n-1] wait to be handed out */
};

static int queue_read(pn_lexctx *ctx, yyscan_t scanner, qtok *q) {
  q->tok = pn_scan_token(&q->val, &q->loc, scanner);
  (void)ctx;
  return q->tok;
}

/* After an #if: read the condition and what follows; rewrite when it is the idiom. */
static void lookahead_if(pn_lexctx *ctx, yyscan_t scanner) {
  struct pn_tokq *q = ctx->queue;
  int n = 1, depth = 0;
  if (queue_read(ctx, scanner, &q->t[n]) != '(') { q->n = 2; return; }
  depth = 1;
  n++;
  while (depth > 0 && n < QUEUE_MAX - 8) {
    int tok = queue_read(ctx, scanner, &q->t[n++]);
    if (tok == '(') depth++;
    else if (tok == ')') depth--;
    else if (tok == 0) break;
  }
  static const int idiom[6] = {WORD, '{', ELSE, WORD, '{', END};
  int matched = 0;
  if (depth == 0) {
    while (matched < 6 && queue_read(ctx, scanner, &q->t[n]) == idiom[matched]) { n++; matched++; }
    if (matched < 6) n++;   /* the token that broke the match is queued too */
  }
  q->n = n;
  if (matched == 6) {
    /* IF ( … ) W1 { ELSE W2 { END  →  IF ( … ) W1 ELSE W2 END { */
    int b = n - 6;
    qtok open = q->t[b + 4];
    q->t[b + 1] = q->t[b + 2];
    q->t[b + 2] = q->t[b + 3];
    q->t[b + 3] = q->t[b + 5];
    q->t[b + 4] = open;
    q->n = n - 1;
    if (ctx->n_braces > 0) {            /* one '{' of the two is gone */
      ctx->braces[ctx->n_braces - 2 >= 0 ? ctx->n_braces - 2 : 0] = ctx->braces[ctx->n_braces - 1];
      ctx->n_braces--;
    }
  }
}

int pn_yylex(PN_YYSTYPE *lval, PN_YYLTYPE *lloc, yyscan_t scanner) {
  pn_lexctx *ctx = pn_yyget_extra(scanner);
  struct pn_tokq *q = ctx->queue;
  if (q->n == 0) {
    q->head = 0;
    if (queue_read(ctx, scanner, &q->t[0]) == IF) lookahead_if(ctx, scanner);
    else q->n = 1;
  }
  qtok *t = &q->t[q->head++];
  q->n--;
  *lval = t->val;
  *lloc = t->loc;
  return t->tok;
}

pn_ast *pn_parse_source(const pn_source *src) {
  pn_lexctx ctx = {0};
  yyscan_t scanner;
  ctx.src = src;
  ctx.queue = calloc(1, sizeof *ctx.queue);
  if (!ctx.queue) { perror("penumbra"); exit(3); }
  if (pn_yylex_init_extra(&ctx, &scanner) != 0) { perror("penumbra"); exit(3); }
  pn_yy_scan_bytes(src->text, (int)src->len, scanner);
  int errors_before = pn_diag_errors();
  int rc = pn_yyparse(scanner, &ctx);
  pn_yylex_destroy(scanner);
  free(ctx.braces);
  for (int i = 0; i < ctx.queue->n; i++) {   /* tokens read ahead but never parsed */
    qtok *t = &ctx.queue->t[ctx.queue->head + i];
    if (t->tok == STRING || t->tok == IDENT || t->tok == BADDIRECTIVE) free(t->val.str);
  }
  free(ctx.queue);
  if (rc != 0 || pn_diag_errors() > errors_before) return NULL;
  return ctx.root;
}
