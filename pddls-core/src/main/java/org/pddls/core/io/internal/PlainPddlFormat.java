package org.pddls.core.io.internal;

import java.util.List;
import org.pddls.core.write.WriterSettings;

/** {@code pddl}: plain PDDL 3.1 that any planner reads; the writer drops {@code :context} and {@code :semantics}. */
public final class PlainPddlFormat extends PddlTextFormat {
  public PlainPddlFormat() {
    super("pddl", List.of(".pddl"), WriterSettings.PLAIN_PDDL);
  }
}
