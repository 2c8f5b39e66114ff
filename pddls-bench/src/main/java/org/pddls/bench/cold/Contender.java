package org.pddls.bench.cold;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

/**
 * One way of running a resolution cold: our CLI ({@code pddls resolve ... --out DIR}, through the launcher
 * or {@code java -jar}) or IBM's {@code pddlsc PROBLEM -d DOMAIN -r KB... -o FILE}.
 *
 * @param prefix the command before the tool's own arguments
 * @param environment added to the child's environment (the launcher's {@code PDDLS_JAVA})
 */
record Contender(String name, List<String> prefix, Map<String, String> environment, boolean ibm) {

  Contender {
    prefix = List.copyOf(prefix);
    environment = Map.copyOf(environment);
  }

  /** The command for {@code c}, writing into {@code out} (a folder for ours, a file for IBM's). */
  List<String> command(ColdCase c, Path out) {
    List<String> cmd = new ArrayList<>(prefix);
    if (ibm) {
      cmd.addAll(List.of(c.problem().toString(), "-d", c.domain().toString(), "-r"));
      c.knowledge().forEach(k -> cmd.add(k.toString()));
      cmd.addAll(List.of("-o", out.toString()));
    } else {
      cmd.addAll(List.of("resolve", "--domain", c.domain().toString(), "--problem", c.problem().toString()));
      c.knowledge().forEach(k -> cmd.addAll(List.of("--kb", k.toString())));
      cmd.addAll(List.of("--out", out.toString()));
    }
    return cmd;
  }
}
