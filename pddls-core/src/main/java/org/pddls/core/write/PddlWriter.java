package org.pddls.core.write;

import java.util.function.UnaryOperator;
import org.pddls.core.model.Effect;
import org.pddls.core.model.Expression;
import org.pddls.core.model.Formula;
import org.pddls.core.model.InitElement;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.Type;
import org.pddls.core.write.internal.DocumentWriter;
import org.pddls.core.write.internal.FlatText;

/**
 * The canonical writer: deterministic, readable PDDL (sections in a fixed order, one structure per block),
 * such that parsing what it writes gives back an equal model. Writing is linear in the size of the model;
 * {@link #write(PddlDocument, Appendable)} streams, so give it a buffered writer for large problems.
 * Thread-safe: a writer holds only its settings.
 *
 * <p>The static methods print one construct on one line, spelled as the document writer spells it: what
 * messages, reports and other writers quote. No printer recurses as deep as a formula is nested, so every
 * depth the parser accepts ({@link org.pddls.core.parser.ParserSettings#maxNestingDepth()}) can be written.
 */
public final class PddlWriter {

  private final WriterSettings settings;

  private PddlWriter(WriterSettings settings) {
    this.settings = settings;
  }

  public static PddlWriter create(WriterSettings settings) {
    return new PddlWriter(settings);
  }

  public WriterSettings settings() {
    return settings;
  }

  public String write(PddlDocument document) {
    StringBuilder sb = new StringBuilder();
    write(document, sb);
    return sb.toString();
  }

  /**
   * Writes {@code document}, ending with a newline.
   *
   * @throws java.io.UncheckedIOException when {@code out} fails
   */
  public void write(PddlDocument document, Appendable out) {
    DocumentWriter.write(document, settings.includeContext(), settings.indent(), out);
  }

  /** A formula (an atom is one) on one line: {@code (on a b)}, {@code (and (p ?x) (not (q)))}. */
  public static String formula(Formula formula) {
    return FlatText.formula(formula);
  }

  /**
   * A formula on one line with its free variables and its objects renamed (a literal under a binding:
   * {@code (clear c)} for {@code (clear ?to)}); variables a quantifier binds inside it keep their names.
   */
  public static String formula(Formula formula, UnaryOperator<String> freeVariables, UnaryOperator<String> objects) {
    return FlatText.formula(formula, freeVariables, objects);
  }

  /** An expression on one line with its free variables and its objects renamed. */
  public static String expression(
      Expression expression, UnaryOperator<String> freeVariables, UnaryOperator<String> objects) {
    return FlatText.expression(expression, freeVariables, objects);
  }

  /** An effect on one line. */
  public static String effect(Effect effect) {
    return FlatText.effect(effect);
  }

  /** A term or numeric expression on one line: {@code ?x}, {@code a}, {@code (+ (f a) 1)}. */
  public static String expression(Expression expression) {
    return FlatText.expression(expression);
  }

  /** An element of {@code :init} on one line. */
  public static String init(InitElement element) {
    return FlatText.init(element);
  }

  /** A type as written after {@code -}: {@code t} or {@code (either a b)}; {@code null} is {@code object}. */
  public static String type(Type type) {
    return FlatText.type(type);
  }
}
