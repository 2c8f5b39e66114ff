package org.pddls.reasoning.ask;

import java.util.Locale;
import java.util.Objects;
import org.pddls.reasoning.owl.Entailment;

/**
 * What the knowledge says of one literal: {@code entailed} (it holds in every model), {@code contradicted}
 * (its negation does) or {@code not-entailed} (neither: open world, unknown), and why.
 *
 * @param question the literal asked
 * @param entailment the answer for the literal as written (for {@code (not X)}, X's answer turned around)
 * @param reason why: where it was asserted, which reasoner inferred it, which rule established it; for a
 *     negated literal, prefixed {@code the atom: } since the reason is about X
 */
public record LiteralAnswer(LiteralQuestion question, Entailment entailment, String reason) {

  public LiteralAnswer {
    Objects.requireNonNull(question, "question");
    Objects.requireNonNull(entailment, "entailment");
    Objects.requireNonNull(reason, "reason");
  }

  /** {@code entailed}, {@code contradicted} or {@code not-entailed}. */
  public String word() {
    return entailment.name().toLowerCase(Locale.ROOT).replace('_', '-');
  }

  /** {@code word literal: reason}, the line {@code pddls ask} prints. */
  public String line() {
    return word() + " " + question.text() + ": " + reason;
  }
}
