package org.pddls.core.parser.internal;

import java.math.BigDecimal;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.antlr.v4.runtime.tree.TerminalNode;
import org.pddls.core.model.And;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Comparison;
import org.pddls.core.model.Expression;
import org.pddls.core.model.Formula;
import org.pddls.core.model.Imply;
import org.pddls.core.model.Modal;
import org.pddls.core.model.Not;
import org.pddls.core.model.Or;
import org.pddls.core.model.Preference;
import org.pddls.core.model.Quantified;
import org.pddls.core.model.Quantifier;
import org.pddls.core.model.Timed;
import org.pddls.core.model.TimeSpecifier;
import org.pddls.core.parser.antlr.PddlsGrammar;
import org.pddls.core.parser.antlr.PddlsGrammarBaseVisitor;

/** Goal descriptions of every kind: preconditions, goals, conditions, durations, trajectory constraints. */
final class FormulaBuilder extends PddlsGrammarBaseVisitor<Formula> {

  private final Builders b;

  FormulaBuilder(Builders b) {
    this.b = b;
  }

  /** {@code ()} and {@code (and)} are both the empty conjunction. */
  Formula goalOrEmpty(PddlsGrammar.GoalOrEmptyContext ctx) {
    if (ctx.goal() == null) {
      return new And(List.of(), b.span(ctx));
    }
    return ctx.goal().accept(this);
  }

  private List<Formula> all(List<PddlsGrammar.GoalContext> goals) {
    List<Formula> result = new ArrayList<>(goals.size());
    for (PddlsGrammar.GoalContext g : goals) {
      result.add(g.accept(this));
    }
    return result;
  }

  @Override
  public Formula visitAndGoal(PddlsGrammar.AndGoalContext ctx) {
    return new And(all(ctx.goal()), b.span(ctx));
  }

  @Override
  public Formula visitOrGoal(PddlsGrammar.OrGoalContext ctx) {
    return new Or(all(ctx.goal()), b.span(ctx));
  }

  @Override
  public Formula visitNotGoal(PddlsGrammar.NotGoalContext ctx) {
    return new Not(ctx.goal().accept(this), b.span(ctx));
  }

  @Override
  public Formula visitImplyGoal(PddlsGrammar.ImplyGoalContext ctx) {
    return new Imply(ctx.goal(0).accept(this), ctx.goal(1).accept(this), b.span(ctx));
  }

  @Override
  public Formula visitQuantifiedGoal(PddlsGrammar.QuantifiedGoalContext ctx) {
    Quantifier q = ctx.EXISTS() != null ? Quantifier.EXISTS : Quantifier.FORALL;
    return new Quantified(
        q, b.typedLists.variables(ctx.typedVariables()), ctx.goal().accept(this), b.span(ctx));
  }

  @Override
  public Formula visitPreferenceGoal(PddlsGrammar.PreferenceGoalContext ctx) {
    String name = ctx.name() == null ? null : b.name(ctx.name().getStart());
    return new Preference(name, ctx.goal().accept(this), b.span(ctx));
  }

  @Override
  public Formula visitTimedGoal(PddlsGrammar.TimedGoalContext ctx) {
    return new Timed(timeSpecifier(ctx.timeSpecifier()), ctx.goal().accept(this), b.span(ctx));
  }

  static TimeSpecifier timeSpecifier(PddlsGrammar.TimeSpecifierContext ctx) {
    if (ctx.OVER() != null) {
      return TimeSpecifier.OVER_ALL;
    }
    return ctx.START() != null ? TimeSpecifier.AT_START : TimeSpecifier.AT_END;
  }

  @Override
  public Formula visitUnaryModalGoal(PddlsGrammar.UnaryModalGoalContext ctx) {
    return modal(ctx.getChild(1), List.of(), List.of(ctx.goal().accept(this)), ctx);
  }

  @Override
  public Formula visitBinaryModalGoal(PddlsGrammar.BinaryModalGoalContext ctx) {
    return modal(ctx.getChild(1), List.of(), all(ctx.goal()), ctx);
  }

  @Override
  public Formula visitBoundedModalGoal(PddlsGrammar.BoundedModalGoalContext ctx) {
    return modal(ctx.getChild(1), numbers(ctx.NUMBER()), List.of(ctx.goal().accept(this)), ctx);
  }

  @Override
  public Formula visitAlwaysWithinGoal(PddlsGrammar.AlwaysWithinGoalContext ctx) {
    return modal(ctx.getChild(1), numbers(List.of(ctx.NUMBER())), all(ctx.goal()), ctx);
  }

  @Override
  public Formula visitHoldDuringGoal(PddlsGrammar.HoldDuringGoalContext ctx) {
    return modal(ctx.getChild(1), numbers(ctx.NUMBER()), List.of(ctx.goal().accept(this)), ctx);
  }

  private List<BigDecimal> numbers(List<TerminalNode> tokens) {
    List<BigDecimal> result = new ArrayList<>(tokens.size());
    for (TerminalNode t : tokens) {
      result.add(b.number(t.getSymbol()));
    }
    return result;
  }

  private List<BigDecimal> numbers(TerminalNode token) {
    return numbers(List.of(token));
  }

  private Modal modal(
      org.antlr.v4.runtime.tree.ParseTree operator,
      List<BigDecimal> numbers,
      List<Formula> operands,
      org.antlr.v4.runtime.ParserRuleContext ctx) {
    // The operator is a keyword: its canonical spelling is the lower-case one.
    return new Modal(operator.getText().toLowerCase(Locale.ROOT), numbers, operands, b.span(ctx));
  }

  @Override
  public Formula visitComparisonGoal(PddlsGrammar.ComparisonGoalContext ctx) {
    String op = ctx.comparisonOperator().getText();
    ExpressionBuilder operands = op.equals("=") ? b.objectsFirst : b.functionsFirst;
    Expression left = operands.build(ctx.expression(0));
    Expression right = operands.build(ctx.expression(1));
    return new Comparison(op, left, right, b.span(ctx));
  }

  @Override
  public Formula visitAtomGoal(PddlsGrammar.AtomGoalContext ctx) {
    return new Atom(b.name(ctx.headName().getStart()), b.terms.all(ctx.term()), b.span(ctx));
  }
}
