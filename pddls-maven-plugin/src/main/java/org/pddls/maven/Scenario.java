package org.pddls.maven;

import java.util.ArrayList;
import java.util.List;

/**
 * One {@code <scenario>} of the plugin's configuration, as Maven fills it: paths relative to the project.
 *
 * <pre>{@code
 * <scenario>
 *   <name>insert</name>                                   <!-- optional: default the problem's file name -->
 *   <domains><domain>src/main/pddls/domain.pddls</domain></domains>
 *   <problem>src/main/pddls/problem.pddls</problem>
 *   <knowledge><file>src/main/knowledge/commonsense.ttl</file></knowledge>
 *   <expect>solvable</expect>                              <!-- or unsolvable -->
 *   <maxSteps>4</maxSteps>                                 <!-- optional -->
 * </scenario>
 * }</pre>
 */
public class Scenario {

  private String name;
  private List<String> domains = new ArrayList<>();
  private String problem;
  private List<String> knowledge = new ArrayList<>();
  private String expect = "solvable";
  private Integer maxSteps;

  /** How messages and {@code target/pddls/NAME/} name it. */
  public String name() {
    if (name != null && !name.isBlank()) {
      return name;
    }
    String p = problem == null ? "scenario" : problem.replace('\\', '/');
    String file = p.substring(p.lastIndexOf('/') + 1);
    int dot = file.lastIndexOf('.');
    return dot > 0 ? file.substring(0, dot) : file;
  }

  public List<String> domains() {
    return domains == null ? List.of() : domains;
  }

  public String problem() {
    return problem;
  }

  public List<String> knowledge() {
    return knowledge == null ? List.of() : knowledge;
  }

  public String expect() {
    return expect == null ? "solvable" : expect.trim();
  }

  public Integer maxSteps() {
    return maxSteps;
  }

  @Override
  public String toString() {
    return name();
  }
}
