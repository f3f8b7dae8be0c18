"""The bibliography: every paper and standard randvib's docstrings cite, in full.

Docstrings cite a work by author and year and its key in brackets, e.g. "Sun (2013) eq. 69
[sun2013]"; the key is an entry of :data:`REFERENCES` (the documentation renders them as
links; a test checks that every bracketed key exists and every entry is cited). The teaching
notebooks (``notebooks/``) cite the same way; the works only they cite are the moving-load
closed forms of Kenney (1954) [kenney1954] and Frýba (1999) [fryba1999], the quarter-car
closed forms of Gobbi & Mastinu (2001) [gobbi2001], the dynamic-load magnitudes of
Cebon (1999) [cebon1999], the spectral-estimation textbook of Bendat & Piersol (2010)
[bendat2010], the layered-system theory of Burmister (1945) [burmister1945] and the SLSQP
algorithm of Kraft (1988) [kraft1988] (scipy's ``method="SLSQP"``).

Examples
--------
>>> print(cite("sun2013"))
L. Sun (2013), "An overview of a unified theory of dynamics of vehicle–pavement interaction \
under moving and stochastic load", Journal of Modern Transportation 21(3):135–162.
"""

from __future__ import annotations

__all__ = ["REFERENCES", "cite"]

#: key -> full citation.
REFERENCES: dict[str, str] = {
    # ---- the five papers randvib grew from
    "sun2013": 'L. Sun (2013), "An overview of a unified theory of dynamics of '
               'vehicle–pavement interaction under moving and stochastic load", Journal of '
               "Modern Transportation 21(3):135–162.",
    "chen2019": 'Y. Chen, Y. Zhang, F. Du, L. Wang, Y. Wan (2019), "Dynamic modeling and '
                'simulation of 4X4 wheeled vehicle", Journal of Physics: Conference Series '
                "1303:012060.",
    "xia2015": 'R. Xia, J. Li, J. He, D. Shi (2015), "Effect analysis of vehicle system '
               'parameters on dynamic response of pavement", Mathematical Problems in '
               "Engineering 2015:341490.",
    "kim1997": 'C. W. Kim, M. Kawatani, W. H. Lee (1997), "A study on traffic-induced vibration '
               'of steel girder-bridge by three-dimensional vehicle model on random road '
               'profile", Journal of the Korean Society of Steel Construction (KSSC).',
    "elevendof": '"Establishment of an Eleven-Freedom-Degree Coupling Dynamic Model of Heavy '
                 'Vehicle–Pavement" (journal article; the 7-DOF heavy vehicle of its Table A1 '
                 "and the layered pavement of its Table A2).",
    "ikenaga2000": 'S. Ikenaga, F. L. Lewis, J. Campos, L. Davis (2000), "Active suspension '
                   'control of ground vehicle based on a full-vehicle model", Proceedings of the '
                   "American Control Conference, Chicago, 4019–4024.",
    # ---- standards
    "iso8608": "ISO 8608:2016, Mechanical vibration — Road surface profiles — Reporting of "
               "measured data.",
    "iso2631": "ISO 2631-1:1997, Mechanical vibration and shock — Evaluation of human exposure "
               "to whole-body vibration — Part 1: General requirements.",
    "iso5982": "ISO 5982:2001, Mechanical vibration and shock — Range of idealized values to "
               "characterize seated-body biodynamic response under vertical vibration.",
    "astm_e1926": "ASTM E1926-08, Standard Practice for Computing International Roughness "
                  "Index of Roads from Longitudinal Profile Measurements.",
    "astm_e1489": "ASTM E1489-08, Standard Practice for Computing Ride Number of Roads from "
                  "Longitudinal Profile Measurements Made by an Inertial Profile Measuring "
                  "Device.",
    # ---- road roughness and coherence
    "sayers1995": "M. W. Sayers (1995), \"On the calculation of International Roughness "
                  "Index from longitudinal road profile\", Transportation Research Record "
                  "1501:1–12.",
    "heath1987": 'A. N. Heath (1987), "Application of the isotropic road roughness assumption", '
                 "Journal of Sound and Vibration 115(1):131–144.",
    "gillespie1992": "T. D. Gillespie (1992), Fundamentals of Vehicle Dynamics, SAE.",
    "gradshteyn2007": "I. S. Gradshteyn, I. M. Ryzhik (2007), Table of Integrals, Series, and "
                      "Products, 7th ed., Academic Press.",
    "chrono": "Project Chrono, RandomSurfaceTerrain (vehicle module), projectchrono.org.",
    # ---- human response to vibration
    "fairley1989": 'T. E. Fairley, M. J. Griffin (1989), "The apparent mass of the seated human '
                   'body: vertical vibration", Journal of Biomechanics 22(2):81–94.',
    # ---- random vibration, signal processing, integration
    "caughey1963": 'T. K. Caughey (1963), "Equivalent linearization techniques", Journal of '
                   "the Acoustical Society of America 35(11):1706–1711.",
    "roberts1990": "J. B. Roberts, P. D. Spanos (1990), Random Vibration and Statistical "
                   "Linearization, Wiley.",
    "rice1944": 'S. O. Rice (1944), "Mathematical analysis of random noise", Bell System '
                "Technical Journal 23:282–332.",
    "welch1967": 'P. D. Welch (1967), "The use of fast Fourier transform for the estimation of '
                 'power spectra", IEEE Transactions on Audio and Electroacoustics 15(2):70–73.',
    "newmark1959": 'N. M. Newmark (1959), "A method of computation for structural dynamics", '
                   "Journal of the Engineering Mechanics Division (ASCE) 85(3):67–94.",
    "hetenyi1946": "M. Hetényi (1946), Beams on Elastic Foundation, University of Michigan "
                   "Press.",
    "dirlik1985": "T. Dirlik (1985), Application of computers in fatigue analysis, PhD thesis, "
                  "University of Warwick.",
    "benasciutti2005": 'D. Benasciutti, R. Tovo (2005), "Spectral methods for lifetime '
                       'prediction under wide-band stationary random processes", '
                       "International Journal of Fatigue 27(8):867–877.",
    "zhao1992": 'W. Zhao, M. J. Baker (1992), "On the probability density function of rainflow '
                'stress range for stationary Gaussian processes", International Journal of '
                "Fatigue 14(2):121–135.",
    "wirsching1980": 'P. H. Wirsching, M. C. Light (1980), "Fatigue under wide band random '
                     'stresses", Journal of the Structural Division (ASCE) 106(7):1593–1607.',
    # ---- active and semi-active suspension
    "karnopp1974": 'D. Karnopp, M. J. Crosby, R. A. Harwood (1974), "Vibration control using '
                   'semi-active force generators", Journal of Engineering for Industry (ASME) '
                   "96(2):619–626.",
    "valasek1997": 'M. Valášek, M. Novák, Z. Šika, O. Vaculín (1997), "Extended ground-hook — '
                   'new concept of semi-active control of truck\'s suspension", Vehicle System '
                   "Dynamics 27(5–6):289–303.",
    "hrovat1997": 'D. Hrovat (1997), "Survey of advanced suspension developments and related '
                  'optimal control applications", Automatica 33(10):1781–1817.',
    "nabeya1951": 'S. Nabeya (1951), "Absolute moments in 2-dimensional normal distribution", '
                  "Annals of the Institute of Statistical Mathematics 3(1):2–6.",
    "huang2004": "Y. H. Huang (2004), Pavement Analysis and Design, 2nd ed., Pearson Prentice "
                 "Hall.",
    # ---- fatigue
    "basquin1910": 'O. H. Basquin (1910), "The exponential law of endurance tests", '
                   "Proceedings of the ASTM 10:625–630.",
    "bendat1964": 'J. S. Bendat (1964), "Probability functions for random responses", NASA '
                  "CR-33.",
    "zorman2023": 'A. Zorman, J. Slavič, M. Boltežar (2023), "Vibration fatigue by spectral '
                  'methods — a review with open-source support", Mechanical Systems and Signal '
                  "Processing 190:110149 (the FLife package).",
    "goodman1899": "J. Goodman (1899), Mechanics Applied to Engineering, Longmans, London.",
    "gerber1874": 'W. Gerber (1874), "Bestimmung der zulässigen Spannungen in '
                  'Eisenconstructionen", Zeitschrift des Bayerischen Architekten- und '
                  "Ingenieur-Vereins 6:101–110.",
    "walker1970": 'K. Walker (1970), "The effect of stress ratio during crack propagation and '
                  'fatigue for 2024-T3 and 7075-T6 aluminum", ASTM STP 462, 1–14.',
    "dowling2009": 'N. E. Dowling, C. A. Calhoun, A. Arcari (2009), "Mean stress effects in '
                   'stress-life fatigue and the Walker equation", Fatigue & Fracture of '
                   "Engineering Materials & Structures 32(3):163–179.",
    # ---- road profiles and roughness indices
    "sayers1989": 'M. W. Sayers (1989), "Two quarter-car models for defining road roughness: '
                  'IRI and HRI", Transportation Research Record 1215:165–172.',
    "sayers1996": 'M. W. Sayers, S. M. Karamihas (1996), "Estimation of rideability by '
                  'analyzing longitudinal road profile", Transportation Research Record '
                  "1536:110–116.",
    "janoff1985": "M. S. Janoff, J. B. Nick, P. S. Davit, G. F. Hayhoe (1985), Pavement "
                  "Roughness and Rideability, NCHRP Report 275, Transportation Research "
                  "Board, Washington, D.C.",
    "percival1993": "D. B. Percival, A. T. Walden (1993), Spectral Analysis for Physical "
                    "Applications, Cambridge University Press.",
    "shinozuka1991": 'M. Shinozuka, G. Deodatis (1991), "Simulation of stochastic processes by '
                     'spectral representation", Applied Mechanics Reviews 44(4):191–204.',
    "davenport1964": 'A. G. Davenport (1964), "Note on the distribution of the largest value '
                     'of a random function with application to gust loading", Proceedings of '
                     "the Institution of Civil Engineers 28(2):187–196.",
    # ---- pavement damage
    "asphaltinstitute1982": "The Asphalt Institute (1982), Research and Development of the "
                            "Asphalt Institute's Thickness Design Manual (MS-1), 9th ed., "
                            "Research Report 82-2.",
    "claussen1977": 'A. I. M. Claussen, J. M. Edwards, P. Sommer, P. Ugé (1977), "Asphalt '
                    'pavement design — the Shell method", Proceedings of the 4th International '
                    "Conference on the Structural Design of Asphalt Pavements, Ann Arbor, 39–74.",
    "shell1978": "Shell International Petroleum Company (1978), Shell Pavement Design Manual "
                 "— Asphalt Pavements and Overlays for Road Traffic, London.",
    "wang2011": "L. Wang (2011), Mechanics of Asphalt: Microstructure and Micromechanics, "
                "McGraw-Hill, New York.",
    "winkelbauer2012": 'A. Winkelbauer (2012), "Moments and absolute moments of the normal '
                       'distribution", arXiv:1209.4340.',
    # ---- layered (visco)elastic pavements
    "rayleigh1885": 'Lord Rayleigh (1885), "On waves propagated along the plane surface of an '
                    'elastic solid", Proceedings of the London Mathematical Society 17:4–11.',
    "burmister1945": 'D. M. Burmister (1945), "The general theory of stresses and displacements '
                     'in layered systems", Journal of Applied Physics 16:89–94, 126–127, '
                     "296–302.",
    "timoshenko1970": "S. P. Timoshenko, J. N. Goodier (1970), Theory of Elasticity, 3rd ed., "
                      "McGraw-Hill.",
    "ferry1980": "J. D. Ferry (1980), Viscoelastic Properties of Polymers, 3rd ed., Wiley.",
    "witczak1996": 'M. W. Witczak, O. A. Fonseca (1996), "Revised predictive model for dynamic '
                   '(complex) modulus of asphalt mixtures", Transportation Research Record '
                   "1540:15–23.",
    "booij1982": 'J. C. Booij, G. P. J. M. Thoone (1982), "Generalization of Kramers-Kronig '
                 'transforms and some approximations of relations between viscoelastic '
                 'quantities", Rheologica Acta 21:15–24.',
    "park1999": 'S. W. Park, R. A. Schapery (1999), "Methods of interconversion between linear '
                'viscoelastic material functions. Part I", International Journal of Solids and '
                "Structures 36:1653–1675.",
    "levenberg2016": 'E. Levenberg (2016), "Viscoelastic pavement modeling with a spreadsheet", '
                     "Proceedings of the 8th International Conference on Maintenance and "
                     "Rehabilitation of Pavements (MAIREPAV8), Singapore, 746–755.",
    "skar2020": 'A. Skar, S. Andersen (2020), "ALVA: An adaptive MATLAB package for layered '
                'viscoelastic analysis", Journal of Open Source Software 5(55):2548, '
                "doi:10.21105/joss.02548.",
    # ---- cited by the teaching notebooks
    "kenney1954": 'J. T. Kenney (1954), "Steady-state vibrations of beam on elastic foundation '
                  'for moving load", Journal of Applied Mechanics 21(4):359–364.',
    "fryba1999": "L. Frýba (1999), Vibration of Solids and Structures under Moving Loads, 3rd "
                 "ed., Thomas Telford, London.",
    "gobbi2001": 'M. Gobbi, G. Mastinu (2001), "Analytical description and optimization of the '
                 'dynamic behaviour of passively suspended road vehicles", Journal of Sound and '
                 "Vibration 245(3):457–481.",
    "cebon1999": "D. Cebon (1999), Handbook of Vehicle–Road Interaction, Swets & Zeitlinger, "
                 "Lisse.",
    "bendat2010": "J. S. Bendat, A. G. Piersol (2010), Random Data: Analysis and Measurement "
                  "Procedures, 4th ed., Wiley.",
    "kraft1988": 'D. Kraft (1988), "A software package for sequential quadratic programming", '
                 "Technical Report DFVLR-FB 88-28, DFVLR, Institut für Dynamik der Flugsysteme, "
                 "Oberpfaffenhofen.",
}


def cite(key: str) -> str:
    """The full citation of ``key``.

    Parameters
    ----------
    key : str
        A key of :data:`REFERENCES`, e.g. ``"sun2013"``.

    Returns
    -------
    str
        Authors (year), title, venue.

    Raises
    ------
    KeyError
        Naming the known keys, if ``key`` is not one of them.

    Examples
    --------
    >>> cite("iso2631")[:15]
    'ISO 2631-1:1997'
    """
    try:
        return REFERENCES[key]
    except KeyError:
        raise KeyError(f"key: unknown reference {key!r}; known: {', '.join(REFERENCES)}") \
            from None
