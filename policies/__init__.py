"""policies: visuomotor policies trained on okami-generate datasets (LeRobot policy plugins)."""
