package org.pddls.core.write.internal;

import org.pddls.core.model.Effect;
import org.pddls.core.model.Expression;
import org.pddls.core.model.Formula;
import org.pddls.core.model.InitElement;
import org.pddls.core.model.Type;

/** One-line PDDL text of model constructs, as the canonical writer spells them. */
public final class FlatText {

  private FlatText() {}

  public static String formula(Formula f) {
    return flat(ModelLayout.formula(f));
  }

  public static String effect(Effect e) {
    return flat(ModelLayout.effect(e));
  }

  public static String expression(Expression e) {
    return flat(ModelLayout.expression(e));
  }

  public static String init(InitElement e) {
    return flat(ModelLayout.init(e));
  }

  /** A type as written after {@code -}; {@code null} (none written) is {@code object}. */
  public static String type(Type type) {
    return type == null ? "object" : ModelLayout.type(type);
  }

  private static String flat(Sx sx) {
    StringBuilder sb = new StringBuilder();
    LayoutPrinter.appendFlat(sx, sb);
    return sb.toString();
  }
}
