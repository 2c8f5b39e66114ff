package org.pddls.planner;

/**
 * The caller cancelled the planning call ({@link PlannerSettings#cancelled()}): it stopped where it was and
 * has no answer about the task.
 */
public class PlanningCancelledException extends PlanningException {

  private static final long serialVersionUID = 1L;

  public PlanningCancelledException(String message) {
    super(message);
  }
}
