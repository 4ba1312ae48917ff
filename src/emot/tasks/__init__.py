"""The animator's side: tasks (a character, what to record, how to judge) and their terms."""

from emot.tasks.base import Context, Scenario, Task, TaskTrace
from emot.tasks.loader import load_task

__all__ = ["Context", "Scenario", "Task", "TaskTrace", "load_task"]
