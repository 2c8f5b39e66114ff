package org.pddls.core.io.internal;

import java.util.List;
import org.pddls.core.write.WriterSettings;

/** {@code pddls}: the canonical PDDLS text, {@code :context} and {@code :semantics} included. */
public final class PddlsFormat extends PddlTextFormat {
  public PddlsFormat() {
    super("pddls", List.of(".pddls"), WriterSettings.PDDLS);
  }
}
