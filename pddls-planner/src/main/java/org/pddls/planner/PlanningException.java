package org.pddls.planner;

import org.pddls.core.diag.PddlsException;

/** The root of every exception the planner module throws on purpose. */
public class PlanningException extends PddlsException {

  public PlanningException(String message) {
    super(message);
  }

  public PlanningException(String message, Throwable cause) {
    super(message, cause);
  }
}
