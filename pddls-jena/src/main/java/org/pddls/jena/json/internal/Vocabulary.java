package org.pddls.jena.json.internal;

import java.util.Map;
import java.util.Optional;
import org.pddls.core.model.SpecialValue;

/**
 * The fixed correspondences between model enums/operators and PDDL-JSON kinds, for the encoder and both
 * decoders (JSON and RDF).
 */
public final class Vocabulary {
  private Vocabulary() {}

  /** Fluent update operators as PDDL writes them, and their classes. */
  static final Map<String, String> UPDATE_KINDS =
      Map.of(
          "assign", "pddl:Assign",
          "increase", "pddl:Increase",
          "decrease", "pddl:Decrease",
          "scale-up", "pddl:ScaleUp",
          "scale-down", "pddl:ScaleDown");

  static final Map<SpecialValue.Kind, String> SPECIAL_KINDS =
      Map.of(
          SpecialValue.Kind.TOTAL_TIME, "pddl:TotalTime",
          SpecialValue.Kind.DURATION, "pddl:Duration",
          SpecialValue.Kind.CONTINUOUS_TIME, "pddl:ContinuousTime",
          SpecialValue.Kind.UNDEFINED, "pddl:Undefined");

  /** The class of a fluent update operator PDDL spells as a keyword; empty for any other spelling. */
  public static Optional<String> updateKindOf(String operator) {
    return Optional.ofNullable(UPDATE_KINDS.get(operator));
  }

  public static String specialKindOf(SpecialValue.Kind kind) {
    return SPECIAL_KINDS.get(kind);
  }

  public static Optional<String> updateOperatorOf(String kind) {
    return UPDATE_KINDS.entrySet().stream().filter(e -> e.getValue().equals(kind)).map(Map.Entry::getKey)
        .findFirst();
  }

  public static Optional<SpecialValue.Kind> specialOf(String kind) {
    return SPECIAL_KINDS.entrySet().stream().filter(e -> e.getValue().equals(kind)).map(Map.Entry::getKey)
        .findFirst();
  }
}
