/** How the external planner adapters run processes, find installations and read planner output. */
package org.pddls.planner.external.internal;
