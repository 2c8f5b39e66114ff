package org.pddls.core.parser.internal;

import java.util.List;
import org.pddls.core.model.Action;
import org.pddls.core.model.DerivedPredicate;
import org.pddls.core.model.DurativeAction;
import org.pddls.core.model.Effect;
import org.pddls.core.model.Formula;
import org.pddls.core.model.TypedName;
import org.pddls.core.parser.antlr.PddlsGrammar;

/** Actions, durative actions and derived predicates; their parts may come in any order, once each. */
final class StructureBuilder {

  private static final List<String> ACTION_ORDER = List.of(":parameters", ":precondition", ":effect");
  private static final List<String> DURATIVE_ORDER =
      List.of(":parameters", ":duration", ":condition", ":effect");

  private final Builders b;

  StructureBuilder(Builders b) {
    this.b = b;
  }

  Action action(PddlsGrammar.ActionDefContext ctx) {
    String name = b.name(ctx.name().getStart());
    SectionTracker parts = new SectionTracker(b, "action '" + name + "'", ACTION_ORDER);
    List<TypedName> parameters = List.of();
    Formula precondition = null;
    Effect effect = null;
    for (PddlsGrammar.ActionPartContext part : ctx.actionPart()) {
      if (!parts.enter(part.getStart().getText(), b.span(part.getStart()), false)) {
        continue;
      }
      if (part instanceof PddlsGrammar.ParametersPartContext p) {
        parameters = b.typedLists.variables(p.typedVariables());
      } else if (part instanceof PddlsGrammar.PreconditionPartContext p) {
        precondition = b.formulas.goalOrEmpty(p.goalOrEmpty());
      } else if (part instanceof PddlsGrammar.EffectPartContext p) {
        effect = b.effects.effectOrEmpty(p.effectOrEmpty());
      }
    }
    return new Action(name, parameters, precondition, effect, b.span(ctx));
  }

  DurativeAction durativeAction(PddlsGrammar.DurativeActionDefContext ctx) {
    String name = b.name(ctx.name().getStart());
    SectionTracker parts = new SectionTracker(b, "durative action '" + name + "'", DURATIVE_ORDER);
    List<TypedName> parameters = List.of();
    Formula duration = null;
    Formula condition = null;
    Effect effect = null;
    for (PddlsGrammar.DurativePartContext part : ctx.durativePart()) {
      if (!parts.enter(part.getStart().getText(), b.span(part.getStart()), false)) {
        continue;
      }
      if (part instanceof PddlsGrammar.DurativeParametersPartContext p) {
        parameters = b.typedLists.variables(p.typedVariables());
      } else if (part instanceof PddlsGrammar.DurationPartContext p) {
        duration = b.formulas.goalOrEmpty(p.goalOrEmpty());
      } else if (part instanceof PddlsGrammar.ConditionPartContext p) {
        condition = b.formulas.goalOrEmpty(p.goalOrEmpty());
      } else if (part instanceof PddlsGrammar.DurativeEffectPartContext p) {
        effect = b.effects.effectOrEmpty(p.effectOrEmpty());
      }
    }
    return new DurativeAction(name, parameters, duration, condition, effect, b.span(ctx));
  }

  DerivedPredicate derived(PddlsGrammar.DerivedDefContext ctx) {
    PddlsGrammar.PredicateSkeletonContext head = ctx.predicateSkeleton();
    return new DerivedPredicate(
        b.name(head.name().getStart()),
        b.typedLists.variables(head.typedVariables()),
        ctx.goal().accept(b.formulas),
        b.span(ctx));
  }
}
