package org.pddls.core.parser.internal;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.pddls.core.model.AndEffect;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Delete;
import org.pddls.core.model.Effect;
import org.pddls.core.model.Expression;
import org.pddls.core.model.FluentUpdate;
import org.pddls.core.model.ForallEffect;
import org.pddls.core.model.TimeSpecifier;
import org.pddls.core.model.TimedEffect;
import org.pddls.core.model.WhenEffect;
import org.pddls.core.parser.antlr.PddlsGrammar;
import org.pddls.core.parser.antlr.PddlsGrammarBaseVisitor;

/** Effects of actions and durative actions. */
final class EffectBuilder extends PddlsGrammarBaseVisitor<Effect> {

  private final Builders b;

  EffectBuilder(Builders b) {
    this.b = b;
  }

  /** {@code ()} is the empty effect. */
  Effect effectOrEmpty(PddlsGrammar.EffectOrEmptyContext ctx) {
    if (ctx.effect() == null) {
      return new AndEffect(List.of(), b.span(ctx));
    }
    return ctx.effect().accept(this);
  }

  @Override
  public Effect visitAndEffect(PddlsGrammar.AndEffectContext ctx) {
    List<PddlsGrammar.EffectContext> parts = ctx.effect();
    List<Effect> effects = new ArrayList<>(parts.size());
    for (PddlsGrammar.EffectContext e : parts) {
      effects.add(e.accept(this));
    }
    return new AndEffect(effects, b.span(ctx));
  }

  @Override
  public Effect visitForallEffect(PddlsGrammar.ForallEffectContext ctx) {
    return new ForallEffect(
        b.typedLists.variables(ctx.typedVariables()), ctx.effect().accept(this), b.span(ctx));
  }

  @Override
  public Effect visitWhenEffect(PddlsGrammar.WhenEffectContext ctx) {
    return new WhenEffect(ctx.goal().accept(b.formulas), ctx.effect().accept(this), b.span(ctx));
  }

  @Override
  public Effect visitDeleteEffect(PddlsGrammar.DeleteEffectContext ctx) {
    return new Delete(atom(ctx.atom()), b.span(ctx));
  }

  @Override
  public Effect visitTimedEffect(PddlsGrammar.TimedEffectContext ctx) {
    TimeSpecifier when = ctx.START() != null ? TimeSpecifier.AT_START : TimeSpecifier.AT_END;
    return new TimedEffect(when, ctx.effect().accept(this), b.span(ctx));
  }

  @Override
  public Effect visitUpdateEffect(PddlsGrammar.UpdateEffectContext ctx) {
    String op = ctx.updateOperator().getText().toLowerCase(Locale.ROOT);
    // assign may give an object fluent an object; the other updates are numeric.
    Expression value =
        op.equals("assign")
            ? b.objectsFirst.build(ctx.expression())
            : b.functionsFirst.numeric(ctx.expression());
    return new FluentUpdate(op, b.terms.functionHead(ctx.functionHead()), value, b.span(ctx));
  }

  @Override
  public Effect visitAddEffect(PddlsGrammar.AddEffectContext ctx) {
    return atom(ctx.atom());
  }

  private Atom atom(PddlsGrammar.AtomContext ctx) {
    return new Atom(b.name(ctx.headName().getStart()), b.terms.all(ctx.term()), b.span(ctx));
  }
}
