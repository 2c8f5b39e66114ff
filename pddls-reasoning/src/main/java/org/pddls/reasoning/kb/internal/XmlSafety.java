package org.pddls.reasoning.kb.internal;

import java.util.Optional;
import org.pddls.core.diag.DiagnosticCollector;

/** Runs {@link XmlGuard} on an XML document and reports a refusal. */
final class XmlSafety {
  private XmlSafety() {}

  static boolean passes(DocumentInput in, DiagnosticCollector collector) {
    Optional<String> refusal = XmlGuard.check(in.content());
    refusal.ifPresent(why -> collector.report(RdfReader.unsafeXml(in.name(), why)));
    return refusal.isEmpty();
  }
}
