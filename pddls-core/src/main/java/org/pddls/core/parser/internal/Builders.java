package org.pddls.core.parser.internal;

import java.math.BigDecimal;
import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.Token;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.parser.ParserSettings;

/**
 * What every part of the model builder shares for one input: spans, the diagnostics sink and the settings,
 * and the builders of each kind of construct (they call each other: goals contain expressions, effects
 * contain goals).
 */
final class Builders {

  final Spans spans;
  final ErrorHandler errors;
  final ParserSettings settings;
  final TypedListBuilder typedLists;
  final ExpressionBuilder objectsFirst;
  final ExpressionBuilder functionsFirst;
  final TermBuilder terms;
  final FormulaBuilder formulas;
  final EffectBuilder effects;
  final InitBuilder init;
  final ContextBuilder contexts;
  private final NameTable names;

  /**
   * @param source the text the tokens were lexed from when their indexes are char indexes into it (no
   *     supplementary characters), else null; it lets names be looked up without a String per token
   */
  Builders(Spans spans, ErrorHandler errors, ParserSettings settings, String source) {
    this.spans = spans;
    this.names = new NameTable(source);
    this.errors = errors;
    this.settings = settings;
    this.typedLists = new TypedListBuilder(this);
    this.terms = new TermBuilder(this);
    this.objectsFirst = new ExpressionBuilder(this, ExpressionBuilder.BareName.OBJECT);
    this.functionsFirst = new ExpressionBuilder(this, ExpressionBuilder.BareName.FUNCTION);
    this.formulas = new FormulaBuilder(this);
    this.effects = new EffectBuilder(this);
    this.init = new InitBuilder(this);
    this.contexts = new ContextBuilder(this);
  }

  SourceSpan span(ParserRuleContext ctx) {
    return spans.of(ctx);
  }

  SourceSpan span(Token token) {
    return spans.of(token);
  }

  /**
   * The text of a name token, one String per distinct spelling: a big problem repeats a few predicate and
   * object names millions of times, and the model keeps them.
   */
  String name(Token token) {
    return names.of(token);
  }

  BigDecimal number(Token token) {
    return new BigDecimal(token.getText());
  }

  void error(SourceSpan span, String code, String message, String hint) {
    errors.report(Diagnostic.error(span, code, message, hint));
  }

  /** A warning by default, an error with {@link ParserSettings#strict()}. */
  void quirk(SourceSpan span, String code, String message, String hint) {
    errors.report(
        settings.strict()
            ? Diagnostic.error(span, code, message, hint)
            : Diagnostic.warning(span, code, message, hint));
  }
}
