package org.pddls.core.parser.internal;

import java.util.ArrayList;
import java.util.List;
import org.antlr.v4.runtime.Token;
import org.pddls.core.model.Arithmetic;
import org.pddls.core.model.Expression;
import org.pddls.core.model.FunctionTerm;
import org.pddls.core.model.IsViolated;
import org.pddls.core.model.NumberLiteral;
import org.pddls.core.model.NumericExpression;
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.SpecialValue;
import org.pddls.core.model.Term;
import org.pddls.core.model.Variable;
import org.pddls.core.parser.antlr.PddlsGrammar;
import org.pddls.core.parser.antlr.PddlsGrammarBaseVisitor;
import org.pddls.core.parser.antlr.PddlsLexer;

/**
 * Expressions: numeric ones and the operands of comparisons and updates. A bare name is ambiguous in PDDL
 * (an object, or a 0-ary function written without parentheses); the syntax alone cannot tell, so the place
 * decides: where an object is the usual reading ({@code (= ?x a)}, {@code (assign (f) a)}, an initial value)
 * it is an {@link ObjectName}, where a number is ({@code (< fuel 5)}, arithmetic, metrics, increase) it is a
 * {@link FunctionTerm} without arguments. The checker, which knows the declarations, has the last word.
 */
final class ExpressionBuilder extends PddlsGrammarBaseVisitor<Expression> {

  enum BareName {
    OBJECT,
    FUNCTION
  }

  private final Builders b;
  private final BareName bareName;

  ExpressionBuilder(Builders b, BareName bareName) {
    this.b = b;
    this.bareName = bareName;
  }

  Expression build(PddlsGrammar.ExpressionContext ctx) {
    return ctx.accept(this);
  }

  /** An expression where only a number makes sense; anything else is reported and replaced by 0. */
  NumericExpression numeric(PddlsGrammar.ExpressionContext ctx) {
    Expression e = b.functionsFirst.build(ctx);
    if (e instanceof NumericExpression n) {
      return n;
    }
    b.error(
        e.span(),
        "not-numeric",
        "expected a numeric expression, found " + describe(e),
        "use a number, a function such as (f ?x), or arithmetic");
    return new NumberLiteral(java.math.BigDecimal.ZERO, e.span());
  }

  private static String describe(Expression e) {
    if (e instanceof Variable v) {
      return "the variable " + v.name();
    }
    if (e instanceof ObjectName o) {
      return "the name " + o.name();
    }
    return "a term";
  }

  @Override
  public Expression visitNumberExpression(PddlsGrammar.NumberExpressionContext ctx) {
    Token t = ctx.getStart();
    return new NumberLiteral(b.number(t), b.span(t));
  }

  @Override
  public Expression visitSpecialExpression(PddlsGrammar.SpecialExpressionContext ctx) {
    Token t = ctx.getStart();
    SpecialValue.Kind kind =
        t.getType() == PddlsLexer.DURATION_VAR ? SpecialValue.Kind.DURATION : SpecialValue.Kind.CONTINUOUS_TIME;
    return new SpecialValue(kind, b.span(t));
  }

  @Override
  public Expression visitVariableExpression(PddlsGrammar.VariableExpressionContext ctx) {
    return new Variable(b.name(ctx.getStart()), b.span(ctx.getStart()));
  }

  @Override
  public Expression visitNameExpression(PddlsGrammar.NameExpressionContext ctx) {
    Token t = ctx.getStart();
    SourceSpan span = b.span(t);
    switch (t.getType()) {
      case PddlsLexer.TOTAL_TIME:
        return new SpecialValue(SpecialValue.Kind.TOTAL_TIME, span);
      case PddlsLexer.UNDEFINED:
        return new SpecialValue(SpecialValue.Kind.UNDEFINED, span);
      default:
        return bareName == BareName.OBJECT
            ? new ObjectName(b.name(t), span)
            : new FunctionTerm(b.name(t), List.of(), span);
    }
  }

  @Override
  public Expression visitArithmeticExpression(PddlsGrammar.ArithmeticExpressionContext ctx) {
    List<PddlsGrammar.ExpressionContext> operands = ctx.expression();
    List<NumericExpression> built = new ArrayList<>(operands.size());
    for (PddlsGrammar.ExpressionContext operand : operands) {
      built.add(numeric(operand));
    }
    return new Arithmetic(ctx.getChild(1).getText(), built, b.span(ctx));
  }

  @Override
  public Expression visitFunctionExpression(PddlsGrammar.FunctionExpressionContext ctx) {
    Token head = ctx.headName().getStart();
    List<PddlsGrammar.TermContext> args = ctx.term();
    if (head.getType() == PddlsLexer.TOTAL_TIME && args.isEmpty()) {
      return new SpecialValue(SpecialValue.Kind.TOTAL_TIME, b.span(ctx));
    }
    if (head.getType() == PddlsLexer.IS_VIOLATED) {
      List<Term> terms = b.terms.all(args);
      if (terms.size() == 1 && terms.get(0) instanceof ObjectName preference) {
        return new IsViolated(preference.name(), b.span(ctx));
      }
      b.error(
          b.span(ctx),
          "syntax",
          "is-violated takes the name of one preference",
          "write (is-violated NAME)");
      return new IsViolated("", b.span(ctx));
    }
    return new FunctionTerm(b.name(head), b.terms.all(args), b.span(ctx));
  }
}
