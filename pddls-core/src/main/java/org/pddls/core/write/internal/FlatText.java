package org.pddls.core.write.internal;

import java.util.Set;
import java.util.function.UnaryOperator;
import org.pddls.core.model.Effect;
import org.pddls.core.model.Expression;
import org.pddls.core.model.Formula;
import org.pddls.core.model.InitElement;
import org.pddls.core.model.Type;

/** One-line PDDL text of model constructs, as the canonical writer spells them. */
public final class FlatText {

  private FlatText() {}

  public static String formula(Formula f) {
    return flat(ModelLayout.AS_WRITTEN.formula(f));
  }

  public static String effect(Effect e) {
    return flat(ModelLayout.AS_WRITTEN.effect(e));
  }

  public static String expression(Expression e) {
    return flat(ModelLayout.AS_WRITTEN.expression(e));
  }

  public static String init(InitElement e) {
    return flat(ModelLayout.AS_WRITTEN.init(e));
  }

  /**
   * A formula or expression with its free variables and its objects renamed; variables a quantifier binds
   * inside it keep their names.
   */
  public static String formula(Formula f, UnaryOperator<String> freeVariables, UnaryOperator<String> objects) {
    return flat(new ModelLayout(new Naming(freeVariables, objects, Set.of())).formula(f));
  }

  public static String expression(Expression e, UnaryOperator<String> freeVariables, UnaryOperator<String> objects) {
    return flat(new ModelLayout(new Naming(freeVariables, objects, Set.of())).expression(e));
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
