"""Control synthesis (section 3, eqs 59-83): the augmented design and truth models (``augment``: road, HPA,
integral and Padé states), the LQR designs with preview (``synthesis``), and the numerical checks a car and
its weights must pass before any design job (``preflight``). Imports the model package only.
"""
