# Controller firmware (the CMOD's control logic) lands here with the end-to-end issue.
